#include <itplan/graph/LazySearch.hpp>

#include <itplan/graph/DistanceFront.hpp>

#include "OpenList.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace itplan::graph {
namespace {

using graph::Edge;
using graph::VertexId;

// Per-vertex search state, kept between searches (one per thread) and reset
// by a generation stamp instead of refilled: a drive of a few hundred
// vertices on a roadmap of a million then costs what it visits, not O(V).
struct Workspace {
  // 24 bytes a vertex: what relaxing it touches, in one place.
  struct Node {
    double g;  // cost so far
    double h;  // the heuristic, computed once per vertex
    Edge reached_by;
    std::uint32_t stamp;  // which search the entry belongs to
  };
  std::vector<Node> nodes;
  std::uint32_t generation = 0;
  OpenList open;  // its storage, reused

  void start(std::size_t n) {
    if (nodes.size() < n) nodes.resize(n, Node{0.0, 0.0, Edge{}, 0});
    if (++generation == 0) {  // wrapped: forget every stamp
      for (auto& node : nodes) node.stamp = 0;
      generation = 1;
    }
  }
};

Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

// One search on the usable edges; the path and its cost, or not found. A*
// with a 4-ary heap and lazy deletion (stale entries skipped when popped),
// which also reopens vertices should the heuristic be inconsistent;
// Dijkstra is A* with h = 0. Both stop when the target is popped. Ties break
// by vertex id, so the path does not depend on the heap's history.
Path search_once(const graph::Roadmap& roadmap, VertexId source, VertexId target, SearchAlgorithm algorithm,
                 const Heuristic& heuristic, EdgeFilter filter, const core::StopCondition& stop) {
  Workspace& w = workspace();
  w.start(roadmap.num_vertices());
  Workspace::Node* nodes = w.nodes.data();
  const std::uint32_t generation = w.generation;
  const bool informed = algorithm == SearchAlgorithm::astar && heuristic;
  OpenList& open = w.open;
  open.clear();
  nodes[source] = {0.0, informed ? heuristic(source) : 0.0, Edge{}, generation};
  open.push({nodes[source].h, source});
  bool found = false;
  long examined = 0;
  while (!open.empty()) {
    const auto [f, v] = open.pop();
    const double gv = nodes[v].g;
    if (f > gv + nodes[v].h) continue;  // stale: v was reached more cheaply since
    if (v == target) {
      found = true;
      break;
    }
    if (++examined % 1024 == 0) stop.check();
    for (const auto [u, e, weight] : roadmap.out_edges(v)) {
      if (!roadmap.usable(e, filter.motion_only)) continue;
      Workspace::Node& node = nodes[u];
      const double g = gv + weight;
      if (node.stamp != generation) {
        node = {g, informed ? heuristic(u) : 0.0, e, generation};
      } else if (g < node.g) {
        node.g = g;
        node.reached_by = e;
      } else {
        continue;
      }
      open.push({node.g + node.h, u});
    }
  }
  Path path;
  path.searches = 1;
  if (!found) return path;
  path.found = true;
  path.cost = nodes[target].g;
  for (VertexId v = target; v != source;) {
    const Edge e = nodes[v].reached_by;
    path.edges.push_back(e);
    path.vertices.push_back(v);
    v = roadmap.source(e);
  }
  path.vertices.push_back(source);
  std::reverse(path.vertices.begin(), path.vertices.end());
  std::reverse(path.edges.begin(), path.edges.end());
  return path;
}

}  // namespace

std::vector<double> distances_from(const Roadmap& roadmap, VertexId source, EdgeFilter filter,
                                   const core::StopCondition& stop) {
  DistanceFront front(roadmap, source, filter);
  front.grow_to(std::numeric_limits<double>::infinity(), stop);
  return std::move(front).take_distances();
}

Heuristic drive_time_bound(const graph::Roadmap& roadmap, graph::VertexId target, double speed) {
  const geometry::Pose2 goal = roadmap.vertex(target).pose;
  return [&roadmap, goal, speed](VertexId v) {
    const auto& p = roadmap.vertex(v).pose;
    // sqrt, not hypot: no overflow to guard against in a world's coordinates, and 5x cheaper.
    return std::sqrt((p.x - goal.x) * (p.x - goal.x) + (p.y - goal.y) * (p.y - goal.y)) / speed;
  };
}

bool EdgeValidator::validate(graph::Roadmap& roadmap, Edge e) {
  const graph::Verdict v = roadmap.verdict(e);
  if (v != graph::Verdict::unchecked) return v == graph::Verdict::valid;
  const graph::VertexData& a = roadmap.vertex(roadmap.source(e));
  const graph::VertexData& b = roadmap.vertex(roadmap.target(e));
  ++checks_;
  const bool ok = (*spaces_)[a.layer].is_motion_valid(a.pose, b.pose, resolution_);
  roadmap.set_verdict(roadmap.edge(e).motion, ok ? graph::Verdict::valid : graph::Verdict::invalid);
  return ok;
}

Path lazy_shortest_path(graph::Roadmap& roadmap, VertexId source, VertexId target, EdgeValidator& validator,
                        SearchAlgorithm algorithm, const Heuristic& heuristic, EdgeFilter filter,
                        const core::StopCondition& stop) {
  int searches = 0;
  for (;;) {
    stop.check();
    Path path = search_once(roadmap, source, target, algorithm, heuristic, filter, stop);
    path.searches = ++searches;
    if (!path.found) return path;
    // Check the whole path, not only up to the first invalid edge: its other
    // verdicts serve the next search.
    bool valid = true;
    for (const Edge& e : path.edges) valid = validator.validate(roadmap, e) && valid;
    if (valid) return path;
  }
}

}  // namespace itplan::graph
