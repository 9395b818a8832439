// The distance front against Bellman-Ford: grown to any radius, every
// distance below it is exact and every bound is a lower bound; grown all the
// way it is the full Dijkstra; settling a vertex makes its distance exact.
#include <itplan/graph/DistanceFront.hpp>

#include "RandomGraph.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace itplan::test {
namespace {

using graph::VertexId;

bool near(double a, double b) { return a == b || std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b)); }

RC_GTEST_PROP(DistanceFrontProperties, BoundsAreLowerBoundsAndExactInsideTheRadius, ()) {
  const graph::Roadmap r = random_graph();
  const auto n = static_cast<int>(r.num_vertices());
  const auto source = static_cast<VertexId>(*rc::gen::inRange(0, n));
  const std::vector<double> exact = bellman_ford(r, source);
  graph::DistanceFront front(r, source);
  // Grown in a few steps, as a caller asking for more and more would.
  for (int step = 0; step < 3; ++step) {
    front.grow_to(*rc::gen::inRange(0, 3000) / 10.0);
    for (VertexId v = 0; v < r.num_vertices(); ++v) {
      RC_ASSERT(front.bound(v) <= exact[v] + 1e-9 * (1.0 + exact[v]));
      if (exact[v] < front.radius() || front.settled(v)) RC_ASSERT(near(front.bound(v), exact[v]));
      if (!front.settled(v)) RC_ASSERT(exact[v] == kInf || exact[v] >= front.radius() - 1e-9 * (1.0 + front.radius()));
    }
  }
  const auto v = static_cast<VertexId>(*rc::gen::inRange(0, n));
  front.settle(v);
  RC_ASSERT(front.settled(v) == (exact[v] < kInf));
  if (exact[v] < kInf) RC_ASSERT(near(front.bound(v), exact[v]));
}

RC_GTEST_PROP(DistanceFrontProperties, GrownAllTheWayItIsDijkstra, ()) {
  const graph::Roadmap r = random_graph();
  const auto source = static_cast<VertexId>(*rc::gen::inRange(0, static_cast<int>(r.num_vertices())));
  const std::vector<double> exact = bellman_ford(r, source);
  graph::DistanceFront front(r, source);
  front.grow_to(kInf);
  RC_ASSERT(front.radius() == kInf);
  const std::vector<double> all = graph::distances_from(r, source);
  for (VertexId v = 0; v < r.num_vertices(); ++v) {
    RC_ASSERT(near(front.bound(v), exact[v]));
    RC_ASSERT(all[v] == front.bound(v));
  }
}

// A roadmap of a car that cannot reverse: every motion a -> b has its own
// way back b -> a, with another weight and verdict, added just after it or
// (sometimes) later, among other motions.
graph::Roadmap random_one_way_roadmap() {
  graph::Roadmap r;
  const int n = *rc::gen::inRange(2, 40);
  add_random_vertices(r, n);
  std::vector<std::pair<VertexId, VertexId>> later;
  const int m = *rc::gen::inRange(0, 3 * n);
  for (int i = 0; i < m; ++i) {
    const auto a = static_cast<VertexId>(*rc::gen::inRange(0, n)), b = static_cast<VertexId>(*rc::gen::inRange(0, n));
    if (a == b || r.joined(a, b) || r.joined(b, a)) continue;  // one motion a pair, as in a layer
    const auto weight = [&] { return *rc::gen::inRange(1, 500) / 10.0; };
    const std::uint32_t there = r.add_one_way_motion(a, b, weight());
    if (*rc::gen::inRange(0, 4) == 0) r.set_verdict(there, graph::Verdict::invalid);
    if (*rc::gen::inRange(0, 3) == 0)
      later.emplace_back(b, a);
    else
      r.add_one_way_motion(b, a, weight());
  }
  for (const auto& [a, b] : later) r.add_one_way_motion(a, b, *rc::gen::inRange(1, 500) / 10.0);
  return r;
}

// Toward the source: the distances to it, Bellman-Ford over the edges
// turned round; bounds below them, exact inside the radius.
RC_GTEST_PROP(DistanceFrontProperties, TowardTheSourceItIsTheDistancesToIt, ()) {
  const graph::Roadmap r = random_one_way_roadmap();
  const auto source = static_cast<VertexId>(*rc::gen::inRange(0, static_cast<int>(r.num_vertices())));
  std::vector<double> exact(r.num_vertices(), kInf);
  exact[source] = 0.0;
  for (std::size_t round = 0; round < r.num_vertices(); ++round)
    for (const graph::Edge e : r.edges())
      if (r.usable(e) && exact[r.target(e)] + r.edge(e).weight < exact[r.source(e)])
        exact[r.source(e)] = exact[r.target(e)] + r.edge(e).weight;
  graph::DistanceFront front(r, source, {}, graph::Toward::source);
  front.grow_to(*rc::gen::inRange(0, 1500) / 10.0);
  for (VertexId v = 0; v < r.num_vertices(); ++v) {
    RC_ASSERT(front.bound(v) <= exact[v] + 1e-9 * (1.0 + exact[v]));
    if (exact[v] < front.radius()) RC_ASSERT(near(front.bound(v), exact[v]));
  }
  front.grow_to(kInf);
  for (VertexId v = 0; v < r.num_vertices(); ++v) RC_ASSERT(near(front.bound(v), exact[v]));
}

TEST(DistanceFront, SettlesOnlyWhatIsAskedAlongAChain) {
  // A chain 0 - 1 - ... - 9 with edges of 1 s: grown to 3.5 it settles 0..3.
  graph::Roadmap r;
  for (int i = 0; i < 10; ++i) {
    graph::VertexData d;
    d.layer = 0;
    d.pose = {static_cast<double>(i), 0.0, 0.0};
    r.add_vertex(d);
  }
  graph::EdgeData e;
  e.kind = graph::EdgeKind::task;
  e.weight = 1.0;
  for (VertexId i = 0; i + 1 < 10; ++i) r.add_edge(i, i + 1, e);
  graph::DistanceFront front(r, 0);
  EXPECT_EQ(front.radius(), 0.0);
  front.grow_to(3.5);
  EXPECT_EQ(front.settled_count(), 4);
  EXPECT_EQ(front.radius(), 4.0);
  EXPECT_EQ(front.bound(2), 2.0);
  EXPECT_EQ(front.bound(8), 4.0);  // not reached: the radius
  front.settle(6);
  EXPECT_EQ(front.settled_count(), 7);
  EXPECT_EQ(front.bound(6), 6.0);
  EXPECT_EQ(front.settle_next(), 7u);
}

// Over a roadmap of many thousand vertices a front holds what it reached:
// distances along a chain of 6,000 (its pages of 512 vertices made as the
// front gets there) are exact on every page, the last, partial one
// included, and a front grown a little way holds a few pages only.
TEST(DistanceFront, HoldsOnlyThePagesItReached) {
  graph::Roadmap r;
  const VertexId n = 6000;
  for (VertexId i = 0; i < n; ++i) {
    graph::VertexData d;
    d.layer = 0;
    r.add_vertex(d);
  }
  std::vector<double> along(n, 0.0);
  for (VertexId i = 0; i + 1 < n; ++i) {
    const double w = 1.0 + (i * 7919 % 13) / 4.0;
    r.add_motion(i, i + 1, w);
    along[i + 1] = along[i] + w;
  }
  graph::DistanceFront near_start(r, 3);
  near_start.grow_to(100.0);
  EXPECT_LT(near_start.memory_bytes(), 3 * 512 * (sizeof(double) + 1) + n / 512 * sizeof(void*) + 64);
  EXPECT_EQ(near_start.bound(n - 1), near_start.radius());
  EXPECT_FALSE(near_start.settled(n - 1));

  for (const graph::Toward toward : {graph::Toward::away, graph::Toward::source}) {
    graph::DistanceFront front(r, n - 1, {}, toward);
    front.settle(0);
    for (VertexId v = 0; v < n; ++v) ASSERT_TRUE(near(front.bound(v), along[n - 1] - along[v])) << v;
    EXPECT_TRUE(front.settled(0));
    const std::vector<double> all = std::move(front).take_distances();
    ASSERT_EQ(all.size(), n);
    for (VertexId v = 0; v < n; ++v) ASSERT_TRUE(near(all[v], along[n - 1] - along[v])) << v;
  }
}

}  // namespace
}  // namespace itplan::test
