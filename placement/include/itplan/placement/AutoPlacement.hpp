// Automatic placement of templates along shorelines (the report's future
// work): `{template: T, auto: {count: K, between: [A, B]}}` becomes K poses on
// the boundary between kinds A and B, chosen to minimise the mean plan cost
// over the scenario's tasks (or over sampled task pairs). Stations along the
// shorelines are checked once; travel times between them and the tasks come
// from each type's roadmap (TravelTimes); NLopt searches the continuous
// positions: CRS2 with local mutation (global, seeded) and then Subplex
// (local), started from a greedy choice of stations.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/StopCondition.hpp>
#include <itplan/search/Scenario.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace itplan::placement {

// No valid candidate for an automatic placement; says which boundary.
class PlacementError : public std::runtime_error {
 public:
  PlacementError(int placement, const std::string& message) : std::runtime_error(message), placement_(placement) {}
  int placement() const { return placement_; }  // index in the scenario's placements

 private:
  int placement_;
};

struct PlacementOptions {
  long sampled_tasks = 0;       // > 0: optimise for this many seeded random task pairs instead of the scenario's
  double spacing = 0.0;         // metres between stations; 0: a sensible default
  long max_evaluations = 4000;  // of the objective, global and local stages together
};

struct PlacementReport {
  std::vector<templates::Placement> placements;  // the scenario's, automatic ones resolved, in order
  double objective = 0.0;         // mean estimated cost of the result
  double greedy_objective = 0.0;  // of the greedy start
  long evaluations = 0;
  long stations = 0, valid_stations = 0;
  double shoreline_length = 0.0;
  bool fallback = false;  // NLopt failed; the best point it had seen (or the greedy start) was kept
  std::string algorithms;
  double seconds = 0.0;
};

// Throws PlacementError, templates::TemplateError, geometry::TimeLimitReached.
PlacementReport place_templates(const search::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces,
                                std::uint64_t seed, const PlacementOptions& options = {},
                                const geometry::StopCondition& stop = {});

// The scenario with its automatic placements replaced by the report's poses.
search::Scenario with_placements(search::Scenario scenario, const PlacementReport& report);

}  // namespace itplan::placement
