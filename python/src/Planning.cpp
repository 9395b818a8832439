#include "Planning.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/placement/AutoPlacement.hpp>

#include <algorithm>

namespace itplan::python {

PlannedScenario plan_loaded(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed, planner::Method method,
                            std::optional<double> time_limit, const geometry::CancelToken& cancel) {
  PlannedScenario out;
  out.seed = seed.value_or(loaded.scenario.seed.value_or(1));
  geometry::StopCondition stop = time_limit ? geometry::StopCondition::after(*time_limit) : geometry::StopCondition();
  stop.cancelled_by(cancel);
  out.scenario = loaded.scenario;
  const bool automatic = std::any_of(out.scenario.placements.begin(), out.scenario.placements.end(),
                                     [](const templates::Placement& p) { return p.automatic.has_value(); });
  if (automatic) {
    const placement::PlacementReport report =
        placement::place_templates(loaded.scenario, loaded.free_spaces, out.seed, {}, stop);
    if (report.status != planner::Status::solved) throw geometry::Stopped(stop.reason());
    out.scenario = placement::with_placements(std::move(out.scenario), report);
  }
  planner::Planner planner(out.scenario, loaded.free_spaces, out.seed);
  planner::Status built = planner::Status::solved;
  try {
    built = planner.build(stop);
  } catch (const templates::TemplateError& e) {
    const std::string path =
        "templates." + e.template_name() + ".participants[" + std::to_string(e.participant()) + "]";
    throw io::InputError({loaded.source.error(path, e.what())});
  }
  if (built == planner::Status::solved) {
    out.result = planner.plan({.method = method, .stop = stop});
  } else {
    out.result.method = method;
    out.result.queried = out.scenario.tasks;
    planner::mark_unplanned(out.result, 0, built);
  }
  if (cancel.cancelled()) throw geometry::Stopped(geometry::StopReason::cancelled);
  out.json = io::plan_json(out.scenario, out.result, out.seed);
  return out;
}

}  // namespace itplan::python
