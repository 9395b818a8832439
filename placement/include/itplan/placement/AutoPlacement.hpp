// Automatic placement of templates along shorelines (the report's future
// work): `{template: T, auto: {count: K, between: [A, B]}}` becomes K poses on
// the boundary between kinds A and B, chosen to minimise the mean plan cost
// over the scenario's tasks (or over sampled task pairs). Stations along the
// shorelines are checked once; travel times between them and the tasks come
// from each type's roadmap (TravelTimes); NLopt searches the continuous
// positions: CRS2 with local mutation (global, seeded) and then Subplex
// (local), started from a coarse grid of station pairs and greedy choices;
// the best few distinct candidates are then planned for real (close ones
// over several roadmap seeds), and the best is polished: turned and moved
// along its own axis where the template fits and the plan gets cheaper.
#pragma once

#include <itplan/Error.hpp>
#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/planner/Status.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace itplan::placement {

// No valid candidate for an automatic placement; says which boundary.
class PlacementError : public Error {
 public:
  PlacementError(int placement, std::string reason)
      : Error("placements[" + std::to_string(placement) + "]: " + reason),
        placement_(placement),
        reason_(std::move(reason)) {}
  int placement() const { return placement_; }           // index in the scenario's placements
  const std::string& reason() const { return reason_; }  // what() without the placement's key path

 private:
  int placement_;
  std::string reason_;
};

// How positions are chosen: the optimiser, or the references it is measured against.
enum class PlacementSearch {
  optimise,  // greedy stations, then NLopt
  dense,     // every station (one automatic placement) or every pair of stations (two): the limit
  random,    // valid stations drawn at random, seeded
};

struct PlacementOptions {
  PlacementSearch search = PlacementSearch::optimise;
  long sampled_tasks = 0;       // > 0: optimise for this many seeded random task pairs instead of the scenario's
  double spacing = 0.0;         // metres between stations; 0: a sensible default
  long max_evaluations = 4000;  // of the objective, global and local stages together
  // Distinct best candidates of the estimate planned for real, the best plan
  // kept (the scenario's tasks only); 1: trust the estimate.
  long confirm = 4;
  // Then turn and move each automatic placement where that plans cheaper (not
  // along shore normals alone); needs confirm > 1.
  bool polish = true;
};

struct PlacementReport {
  // solved; timeout or cancelled when the stop condition ran out first (no placements then).
  planner::Status status = planner::Status::solved;
  std::vector<templates::Placement> placements;  // the scenario's, automatic ones resolved, in order
  double objective = 0.0;                        // mean estimated cost of the result
  double planned = 0.0;                          // its mean planned cost, when candidates were confirmed by planning
  long confirmed = 0;                            // plans made to judge candidates (one per seed)
  long polished = 0;                             // turns and moves that planned cheaper, kept
  double greedy_objective = 0.0;                 // of the optimiser's greedy start
  long evaluations = 0;
  long stations = 0, valid_stations = 0;
  double shoreline_length = 0.0;
  bool fallback = false;  // NLopt failed; the best point it had seen (or the greedy start) was kept
  double seconds = 0.0;
};

// Whether any placement of the scenario is `auto:` (resolved before planning).
bool has_automatic_placements(const scenario::Scenario& scenario);

// Throws PlacementError when an automatic placement fits nowhere, and
// templates::TemplateError; a stop condition that runs out is the report's status.
PlacementReport place_templates(const scenario::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces,
                                std::uint64_t seed, const PlacementOptions& options = {},
                                const core::StopCondition& stop = {});

// The scenario with its automatic placements replaced by the report's poses.
scenario::Scenario with_placements(scenario::Scenario scenario, const PlacementReport& report);

}  // namespace itplan::placement
