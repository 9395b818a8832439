// What `itplan plan` does for one scenario and seed, as the Python module
// calls it: automatic placements resolved first, then build, plan, and the
// plan.json text. Interruptible: `stop` carries the caller's cancel token.
#pragma once

#include <itplan/geometry/StopCondition.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace itplan::python {

struct PlannedScenario {
  scenario::Scenario scenario;  // placements resolved
  planner::PlanResult result;
  std::string json;  // plan.json's text
  std::uint64_t seed = 1;
};

// The scenario with its automatic placements resolved as `itplan place` and
// `itplan plan` resolve them (unchanged when it has none). Throws
// placement::PlacementError, and geometry::Stopped when `stop` ends it.
scenario::Scenario resolve_placements(const io::LoadedScenario& loaded, std::uint64_t seed,
                                      const geometry::StopCondition& stop);

// Builds the planner's templates and roadmaps; a template that cannot be
// built is an io::InputError at its participant.
planner::Status build(planner::Planner& planner, const io::LoadedScenario& loaded, const geometry::StopCondition& stop);

// One query of a built (or unbuilt: timeout) planner, with its plan.json.
PlannedScenario plan_query(planner::Planner& planner, planner::Status built, const planner::PlanRequest& request);

// Throws io::InputError (a template that cannot be built, at its participant),
// placement::PlacementError, and geometry::Stopped when cancelled.
PlannedScenario plan_loaded(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed, planner::Method method,
                            std::optional<double> time_limit, const geometry::CancelToken& cancel);

}  // namespace itplan::python
