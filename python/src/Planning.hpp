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

// Throws io::InputError (a template that cannot be built, at its participant),
// placement::PlacementError, and geometry::Stopped when cancelled.
PlannedScenario plan_loaded(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed, planner::Method method,
                            std::optional<double> time_limit, const geometry::CancelToken& cancel);

}  // namespace itplan::python
