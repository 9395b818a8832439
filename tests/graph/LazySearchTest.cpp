// The graph search against a reference (Bellman-Ford over every edge): A*
// and Dijkstra find the cheapest path over the usable edges, and the path
// they return adds up to the cost they report.
#include <itplan/graph/LazySearch.hpp>

#include "RandomGraph.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

namespace itplan::test {
namespace {

using graph::VertexId;

void expect_cheapest(graph::SearchAlgorithm algorithm) {
  graph::Roadmap r = random_graph();
  const auto n = static_cast<int>(r.num_vertices());
  const auto source = static_cast<VertexId>(*rc::gen::inRange(0, n));
  const auto target = static_cast<VertexId>(*rc::gen::inRange(0, n));
  const std::vector<geometry::FreeSpace> none;
  graph::EdgeValidator validator(none, 0.1);
  const graph::Path p =
      graph::lazy_shortest_path(r, source, target, validator, algorithm, graph::drive_time_bound(r, target, 1.0));
  const double best = bellman_ford(r, source)[target];
  RC_ASSERT(p.found == (best < kInf));
  if (!p.found) return;
  RC_ASSERT(std::abs(p.cost - best) <= 1e-9 * (1.0 + best));
  RC_ASSERT(p.vertices.front() == source);
  RC_ASSERT(p.vertices.back() == target);
  RC_ASSERT(p.edges.size() + 1 == p.vertices.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < p.edges.size(); ++i) {
    RC_ASSERT(r.usable(p.edges[i]));
    RC_ASSERT(r.source(p.edges[i]) == p.vertices[i]);
    RC_ASSERT(r.target(p.edges[i]) == p.vertices[i + 1]);
    sum += r.edge(p.edges[i]).weight;
  }
  RC_ASSERT(sum == p.cost);
}

RC_GTEST_PROP(LazySearchProperties, AStarFindsTheCheapestPathOverUsableEdges, ()) {
  expect_cheapest(graph::SearchAlgorithm::astar);
}

RC_GTEST_PROP(LazySearchProperties, DijkstraFindsTheCheapestPathOverUsableEdges, ()) {
  expect_cheapest(graph::SearchAlgorithm::dijkstra);
}

TEST(LazySearch, AStarExaminesFewerVerticesThanDijkstraOnAGrid) {
  // A 60 x 60 grid of unit edges, searched corner to near corner: the
  // heuristic must prune, or it does nothing.
  graph::Roadmap r;
  const int side = 60;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      graph::VertexData d;
      d.layer = 0;
      d.pose = {double(i), double(j), 0.0};
      r.add_vertex(d);
    }
  auto id = [&](int i, int j) { return static_cast<VertexId>(j * side + i); };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      graph::EdgeData e;
      e.kind = graph::EdgeKind::task;
      e.weight = 1.0;
      if (i + 1 < side) r.add_edge(id(i, j), id(i + 1, j), e), r.add_edge(id(i + 1, j), id(i, j), e);
      if (j + 1 < side) r.add_edge(id(i, j), id(i, j + 1), e), r.add_edge(id(i, j + 1), id(i, j), e);
    }
  const std::vector<geometry::FreeSpace> none;
  graph::EdgeValidator validator(none, 0.1);
  long astar_calls = 0, dijkstra_calls = 0;
  const auto bound = graph::drive_time_bound(r, id(10, 0), 1.0);
  const graph::Path a = graph::lazy_shortest_path(r, id(0, 0), id(10, 0), validator, graph::SearchAlgorithm::astar,
                                                  [&](VertexId v) { return ++astar_calls, bound(v); });
  const graph::Path d = graph::lazy_shortest_path(r, id(0, 0), id(10, 0), validator, graph::SearchAlgorithm::dijkstra,
                                                  [&](VertexId v) { return ++dijkstra_calls, bound(v); });
  EXPECT_EQ(a.cost, 10.0);
  EXPECT_EQ(d.cost, 10.0);
  EXPECT_EQ(dijkstra_calls, 0);  // Dijkstra asks no heuristic
  // Dijkstra reaches the quarter disc of radius 10 (about 100 vertices);
  // A* with the exact straight-line bound, the row and its neighbours.
  EXPECT_LE(astar_calls, 33);
}

}  // namespace
}  // namespace itplan::test
