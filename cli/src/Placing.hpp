// Resolving a scenario's automatic placements for a command (`place`, and
// `plan` before it plans): the report, or why not (bad input or infeasible),
// already printed.
#pragma once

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

Placed place_or_report(const io::LoadedScenario& loaded, const std::string& file, std::uint64_t seed,
                       const placement::PlacementOptions& options, const core::StopCondition& stop);

}  // namespace itplan::cli
