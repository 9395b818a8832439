#include <itplan/search/LazySearch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

namespace itplan::search {
namespace {

using graph::Edge;
using graph::VertexId;

// Per-vertex search state, kept between searches (one per thread) and reset
// by a generation stamp instead of refilled: a drive of a few hundred
// vertices on a roadmap of a million then costs what it visits, not O(V).
struct Workspace {
  std::vector<double> g;           // cost so far
  std::vector<double> h;           // the heuristic, computed once per vertex
  std::vector<Edge> reached_by;
  std::vector<std::uint32_t> stamp;  // which search the entries belong to
  std::uint32_t generation = 0;

  void start(std::size_t n) {
    if (g.size() < n) {
      g.resize(n);
      h.resize(n);
      reached_by.resize(n);
      stamp.resize(n, 0);
    }
    if (++generation == 0) {  // wrapped: forget every stamp
      std::fill(stamp.begin(), stamp.end(), 0);
      generation = 1;
    }
  }
  bool seen(VertexId v) const { return stamp[v] == generation; }
};

Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

// One search on the usable edges; the path and its cost, or not found. A*
// with a binary heap and lazy deletion (stale entries skipped when popped),
// which also reopens vertices should the heuristic be inconsistent;
// Dijkstra is A* with h = 0. Both stop when the target is popped. Ties break
// by vertex id, so the path does not depend on the heap's history.
Path search_once(const graph::Roadmap& roadmap, VertexId source, VertexId target, SearchAlgorithm algorithm,
                 const Heuristic& heuristic, EdgeFilter filter, const geometry::StopCondition& stop) {
  Workspace& w = workspace();
  w.start(roadmap.num_vertices());
  const bool informed = algorithm == SearchAlgorithm::astar && heuristic;
  auto visit = [&](VertexId v, double g, Edge via) {
    if (!w.seen(v)) {
      w.stamp[v] = w.generation;
      w.h[v] = informed ? heuristic(v) : 0.0;
    } else if (g >= w.g[v]) {
      return false;
    }
    w.g[v] = g;
    w.reached_by[v] = via;
    return true;
  };
  using Entry = std::pair<double, VertexId>;  // (g + h, vertex)
  std::vector<Entry> open;
  const auto later = std::greater<Entry>();
  visit(source, 0.0, Edge{});
  open.emplace_back(w.h[source], source);
  bool found = false;
  long examined = 0;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const auto [f, v] = open.back();
    open.pop_back();
    if (f > w.g[v] + w.h[v]) continue;  // stale: v was reached more cheaply since
    if (v == target) {
      found = true;
      break;
    }
    if (++examined % 1024 == 0) stop.check();
    const double gv = w.g[v];
    for (const auto [u, e] : roadmap.out_edges(v)) {
      if (!roadmap.usable(e)) continue;
      const graph::EdgeData& d = roadmap.edge(e);
      if (filter.motion_only && d.kind != graph::EdgeKind::motion) continue;
      if (!visit(u, gv + d.weight, e)) continue;
      open.emplace_back(w.g[u] + w.h[u], u);
      std::push_heap(open.begin(), open.end(), later);
    }
  }
  Path path;
  path.searches = 1;
  if (!found) return path;
  path.found = true;
  path.cost = w.g[target];
  for (VertexId v = target; v != source;) {
    const Edge e = w.reached_by[v];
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

Heuristic drive_time_bound(const graph::Roadmap& roadmap, graph::VertexId target, double speed) {
  const geometry::Pose2 goal = roadmap.vertex(target).pose;
  return [&roadmap, goal, speed](VertexId v) {
    const auto& p = roadmap.vertex(v).pose;
    return std::hypot(p.x - goal.x, p.y - goal.y) / speed;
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
                        const geometry::StopCondition& stop) {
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

}  // namespace itplan::search
