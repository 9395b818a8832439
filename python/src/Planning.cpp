#include "Planning.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/PlanQuery.hpp>
#include <itplan/run/BenchRow.hpp>

namespace itplan::python {

scenario::Scenario resolve_placements(const io::LoadedScenario& loaded, std::uint64_t seed,
                                      const core::StopCondition& stop) {
  if (!placement::has_automatic_placements(loaded.scenario)) return loaded.scenario;
  const placement::PlacementReport report =
      placement::place_templates(loaded.scenario, loaded.free_spaces, seed, {}, stop);
  if (report.status != planner::Status::solved) throw core::Stopped(stop.reason());
  return placement::with_placements(loaded.scenario, report);
}

std::shared_ptr<planner::Planner> built_planner(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed,
                                                const core::StopCondition& stop) {
  run::RunResult r = run::build_scenario(loaded, {.seed = seed, .stop = stop});
  if (!r.planner || r.built != planner::Status::solved) throw core::Stopped(core::StopReason::cancelled);
  return std::make_shared<planner::Planner>(std::move(*r.planner));
}

PlannedScenario plan_query(planner::Planner& planner, planner::Status built, const planner::PlanRequest& request) {
  PlannedScenario out;
  out.scenario = planner.scenario();
  out.seed = planner.seed();
  out.result = planner::plan_or_unplanned(planner, built, request);
  out.json = io::plan_json(out.scenario, out.result, out.seed);
  return out;
}

PlannedScenario plan_loaded(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed, planner::Method method,
                            std::optional<double> time_limit, const core::CancelToken& cancel) {
  core::StopCondition stop = time_limit ? core::StopCondition::after(*time_limit) : core::StopCondition();
  stop.cancelled_by(cancel);
  run::RunResult r = run::run_scenario(loaded, {.seed = seed, .method = method, .stop = stop});
  if (!r.planner) throw core::Stopped(stop.reason());
  if (cancel.cancelled()) throw core::Stopped(core::StopReason::cancelled);
  PlannedScenario out;
  out.scenario = r.planner->scenario();
  out.seed = r.seed;
  out.json = io::plan_json(out.scenario, r.result, out.seed);
  out.result = std::move(r.result);
  return out;
}

std::vector<std::string> bench_fields(const std::string& text, const std::string& name, std::uint64_t seed,
                                      planner::Method method) {
  const io::LoadedScenario loaded = io::load_scenario_text(text, name);
  try {
    return run::bench_csv_fields(run::bench_row(run::run_scenario(loaded, {.seed = seed, .method = method}), method));
  } catch (const placement::PlacementError&) {
    return run::bench_csv_fields(run::unplaceable_row(seed, method));
  }
}

}  // namespace itplan::python
