#include "Planning.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/TemplateDiagnostic.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/PlanQuery.hpp>

namespace itplan::python {

scenario::Scenario resolve_placements(const io::LoadedScenario& loaded, std::uint64_t seed,
                                      const geometry::StopCondition& stop) {
  if (!placement::has_automatic_placements(loaded.scenario)) return loaded.scenario;
  const placement::PlacementReport report =
      placement::place_templates(loaded.scenario, loaded.free_spaces, seed, {}, stop);
  if (report.status != planner::Status::solved) throw geometry::Stopped(stop.reason());
  return placement::with_placements(loaded.scenario, report);
}

planner::Status build(planner::Planner& planner, const io::LoadedScenario& loaded,
                      const geometry::StopCondition& stop) {
  try {
    return planner.build(stop);
  } catch (const templates::TemplateError& e) {
    throw io::InputError({io::template_diagnostic(loaded, e)});
  }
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
                            std::optional<double> time_limit, const geometry::CancelToken& cancel) {
  const std::uint64_t used = seed.value_or(loaded.scenario.seed.value_or(1));
  geometry::StopCondition stop = time_limit ? geometry::StopCondition::after(*time_limit) : geometry::StopCondition();
  stop.cancelled_by(cancel);
  planner::Planner planner(resolve_placements(loaded, used, stop), loaded.free_spaces, used);
  const planner::Status built = build(planner, loaded, stop);
  PlannedScenario out = plan_query(planner, built, {.method = method, .stop = stop});
  if (cancel.cancelled()) throw geometry::Stopped(geometry::StopReason::cancelled);
  return out;
}

}  // namespace itplan::python
