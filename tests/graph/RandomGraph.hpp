// Random roadmaps for the graph searches' properties, and the reference they
// are held to (Bellman-Ford over every usable edge).
#pragma once

#include <itplan/graph/Roadmap.hpp>

#include <rapidcheck.h>

#include <limits>
#include <vector>

namespace itplan::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::vector<double> bellman_ford(const graph::Roadmap& r, graph::VertexId source) {
  std::vector<double> d(r.num_vertices(), kInf);
  d[source] = 0.0;
  for (std::size_t round = 0; round < r.num_vertices(); ++round)
    for (const graph::Edge e : r.edges())
      if (r.usable(e) && d[r.source(e)] + r.edge(e).weight < d[r.target(e)])
        d[r.target(e)] = d[r.source(e)] + r.edge(e).weight;
  return d;
}

// `n` vertices of layer 0 at points in a 100 m square, on 0.1 m steps.
inline void add_random_vertices(graph::Roadmap& r, int n) {
  for (int i = 0; i < n; ++i) {
    graph::VertexData d;
    d.layer = 0;
    d.pose = {*rc::gen::inRange(0, 1000) / 10.0, *rc::gen::inRange(0, 1000) / 10.0, 0.0};
    r.add_vertex(d);
  }
}

// Points in a 100 m square, edges at least as long in seconds as in metres
// (so that distance at 1 m/s bounds what is left), some of them forbidden.
inline graph::Roadmap random_graph() {
  graph::Roadmap r;
  const int n = *rc::gen::inRange(2, 60);
  add_random_vertices(r, n);
  const int m = *rc::gen::inRange(0, 4 * n);
  for (int i = 0; i < m; ++i) {
    const auto a = static_cast<graph::VertexId>(*rc::gen::inRange(0, n)),
               b = static_cast<graph::VertexId>(*rc::gen::inRange(0, n));
    graph::EdgeData e;
    e.kind = graph::EdgeKind::task;
    const double length = (r.vertex(a).pose.position() - r.vertex(b).pose.position()).norm();
    e.weight = length * (1.0 + *rc::gen::inRange(0, 30) / 10.0);
    e.forbidden = *rc::gen::inRange(0, 5) == 0;
    r.add_edge(a, b, e);
  }
  return r;
}

}  // namespace itplan::test
