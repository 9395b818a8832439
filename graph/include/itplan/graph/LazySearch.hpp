// Shortest paths over the combined roadmap with lazy edge validation (Lazy
// PRM, Bohlin and Kavraki 2000): the search runs on every edge not yet found
// invalid; the unchecked motion edges of the path it returns are then checked
// (verdicts kept for later searches) and it runs again until its path holds
// only valid edges. A* (Hart, Nilsson and Raphael 1968) or Dijkstra, our own
// over the roadmap's compact arrays: 2-3x faster than Boost.Graph's
// astar_search on the same graph (bench/search.cpp), which also spent O(V)
// filling its maps before every search, however short.
// Paper: Sections IV-B (lazy validation) and IV-E (the single graph search).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/graph/SearchAlgorithm.hpp>

#include <functional>
#include <vector>

namespace itplan::graph {

// Checks motion edges with the free space of their layer, counting the checks.
class EdgeValidator {
 public:
  EdgeValidator(const std::vector<geometry::FreeSpace>& spaces, double resolution)
      : spaces_(&spaces), resolution_(resolution) {}
  // Checks the edge's motion if it is unchecked; returns whether it is valid.
  bool validate(graph::Roadmap& roadmap, graph::Edge e);
  long checks() const { return checks_; }

 private:
  const std::vector<geometry::FreeSpace>* spaces_;
  double resolution_;
  long checks_ = 0;
};

// Which edges a search may use besides the usable ones.
struct EdgeFilter {
  bool motion_only = false;  // a robot driving on its own layer
};

struct Path {
  bool found = false;
  double cost = 0.0;
  std::vector<graph::VertexId> vertices;
  std::vector<graph::Edge> edges;  // edges[i] leads from vertices[i] to vertices[i + 1]
  int searches = 0;                // graph searches run, one more per path found invalid
};

// A lower bound on the cost from a vertex to the target; empty for none.
using Heuristic = std::function<double(graph::VertexId)>;

// Straight-line distance to `target`'s position over `speed`: a lower bound
// on driving there within one layer (a motion lasts at least distance / speed).
Heuristic drive_time_bound(const graph::Roadmap& roadmap, graph::VertexId target, double speed);

// Dijkstra from `source` to every vertex over the usable edges as they stand
// (nothing is validated): seconds, infinity where it does not reach. The
// same open list as lazy_shortest_path. Throws core::Stopped.
std::vector<double> distances_from(const Roadmap& roadmap, VertexId source, EdgeFilter filter = {},
                                   const core::StopCondition& stop = {});

// Throws core::Stopped when `stop` expires.
Path lazy_shortest_path(graph::Roadmap& roadmap, graph::VertexId source, graph::VertexId target,
                        EdgeValidator& validator, SearchAlgorithm algorithm, const Heuristic& heuristic,
                        EdgeFilter filter = {}, const core::StopCondition& stop = {});

}  // namespace itplan::graph
