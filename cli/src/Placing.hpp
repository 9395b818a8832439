// Resolving a scenario's automatic placements for a command (`place`, and
// `plan` before it plans): the report, or why not (bad input or infeasible),
// already printed.
#pragma once

#include <itplan/run/Run.hpp>

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/placement/AutoPlacement.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace itplan::cli {

struct Placed {
  int status = 0;  // kSolved when `report` holds the resolved placements
  std::optional<placement::PlacementReport> report;
};

// An automatic placement that fits nowhere, at its `auto` key's line and column.
void report_placement_error(const io::LoadedScenario& loaded, const placement::PlacementError& e);

// Placed and built for a command that plans more than once (simulate,
// serve): the run, or nothing with why already printed and `status` set
// (an automatic placement that fits nowhere, a template that cannot be built).
std::optional<run::RunResult> build_or_report(const io::LoadedScenario& loaded, const run::RunOptions& options,
                                              int& status);

Placed place_or_report(const io::LoadedScenario& loaded, const std::string& file, std::uint64_t seed,
                       const placement::PlacementOptions& options, const core::StopCondition& stop);

}  // namespace itplan::cli
