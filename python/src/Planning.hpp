// What `itplan plan` does for one scenario and seed, as the Python module
// calls it, through run::run_scenario (the one pipeline): automatic
// placements resolved first, then build, plan, and the plan.json text.
// Interruptible: `stop` carries the caller's cancel token.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Run.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace itplan::python {

struct PlannedScenario {
  scenario::Scenario scenario;  // placements resolved
  planner::PlanResult result;
  std::string json;  // plan.json's text
  std::uint64_t seed = run::kDefaultSeed;
};

// The scenario with its automatic placements resolved as `itplan place` and
// `itplan plan` resolve them (unchanged when it has none). Throws
// placement::PlacementError, and core::Stopped when `stop` ends it.
scenario::Scenario resolve_placements(const io::LoadedScenario& loaded, std::uint64_t seed,
                                      const core::StopCondition& stop);

// Placed and built, for a Planner that answers many queries. Throws as
// run::build_scenario does, and core::Stopped when `stop` ends it first.
std::shared_ptr<planner::Planner> built_planner(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed,
                                                const core::StopCondition& stop);

// One query of a built (or unbuilt: timeout) planner, with its plan.json.
PlannedScenario plan_query(planner::Planner& planner, planner::Status built, const planner::PlanRequest& request);

// Throws io::InputError (a template that cannot be built, at its participant),
// placement::PlacementError, and core::Stopped when cancelled or when
// the time limit ends placing.
PlannedScenario plan_loaded(const io::LoadedScenario& loaded, std::optional<std::uint64_t> seed, planner::Method method,
                            std::optional<double> time_limit, const core::CancelToken& cancel);

// One trial of a sweep: the fields of `itplan bench`'s CSV row for `seed`
// and `method` (run::bench_csv_fields). Throws io::InputError.
std::vector<std::string> bench_fields(const std::string& text, const std::string& name, std::uint64_t seed,
                                      planner::Method method);

}  // namespace itplan::python
