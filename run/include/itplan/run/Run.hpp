// The one place where a loaded scenario becomes a plan, as `itplan plan`,
// `itplan bench`, `itplan place` (its confirming plan) and the Python module
// run it: automatic placements resolved for the seed, the planner built, the
// tasks planned, or marked unplanned when building ran out of time. Callers
// map the result to what they show: exit statuses and files, exceptions and
// objects, CSV rows (BenchRow.hpp).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/Planner.hpp>

#include <cstdint>
#include <functional>
#include <optional>

namespace itplan::run {

// The seed of a run that neither its caller nor its scenario names.
inline constexpr std::uint64_t kDefaultSeed = 1;

// The caller's seed, else the scenario's, else kDefaultSeed.
std::uint64_t seed_for(const scenario::Scenario& scenario, std::optional<std::uint64_t> given);

enum class Stage { placing, building, planning };

struct RunResult;

struct RunOptions {
  std::optional<std::uint64_t> seed{};  // seed_for(scenario, seed) is used
  planner::Method method = planner::Method::it;
  core::StopCondition stop{};             // placing, building and planning together
  placement::PlacementOptions placing{};  // for `auto:` placements
  // Told as each stage starts (placing only when there is one), with what
  // the run holds so far (the placement before building, the built planner before planning).
  std::function<void(Stage, const RunResult&)> stage{};
  std::function<void(const planner::PlanProgress&)> progress{};
};

struct RunResult {
  std::uint64_t seed = kDefaultSeed;
  // The resolved placements, when the scenario had `auto:` ones.
  std::optional<placement::PlacementReport> placement;
  // Empty when placing ran out of time (status() is then the placement's,
  // and run_scenario's result has every task unplanned with it).
  std::optional<planner::Planner> planner;
  planner::Status built = planner::Status::solved;  // timeout: the tasks are marked unplanned
  planner::PlanResult result;

  // The run's outcome: the plan's, or the placement's when it stopped first.
  planner::Status status() const { return planner ? result.status : placement->status; }
  double placing_s() const { return placement ? placement->seconds : 0.0; }
  // Placing, building the templates and the roadmaps: what a bench row calls preprocessing.
  double preprocessing_s() const;
};

// Placed and built, not planned (a planner to answer many queries). Throws
// placement::PlacementError (an automatic placement that fits nowhere) and
// io::InputError (a template that cannot be built, located at its
// participant in the scenario's text).
RunResult build_scenario(const io::LoadedScenario& loaded, const RunOptions& options);

// build_scenario, then the scenario's tasks planned (unplanned when placing
// or building ran out of time). Throws as build_scenario does.
RunResult run_scenario(const io::LoadedScenario& loaded, const RunOptions& options);

// The scenario the result's plan is of: the planner's (placements resolved),
// or, when placing ran out of time, the loaded one with only the
// placements that have a pose (the automatic ones were not resolved).
scenario::Scenario planned_scenario(const io::LoadedScenario& loaded, const RunResult& run);

}  // namespace itplan::run
