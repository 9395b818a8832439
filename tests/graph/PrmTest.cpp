// The roadmap's storage and the PRM's construction: the same roadmap for any
// number of threads, the samples of one thread drawing in order, eager checks
// that agree with the free space.
#include "support/Worlds.hpp"

#include <itplan/Error.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Components.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/graph/Prm.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace itplan::test {
namespace {

using graph::Roadmap;
using graph::VertexId;

// A world with obstacles, so that samples and motions are both accepted and refused.
geometry::World cluttered_world() {
  geometry::World w = river_world();
  for (int i = 0; i < 6; ++i) {
    const double x = 5 + 6.5 * i;
    w.obstacles.push_back({{{x, 40}, {x + 3, 40}, {x + 3, 43}, {x, 43}}});
  }
  return w;
}

struct Built {
  Roadmap roadmap;
  std::vector<VertexId> members;
  std::uint64_t rng_after = 0;
};

Built build(const geometry::FreeSpace& space, const geometry::AgentType& type, long samples, unsigned threads,
            bool check) {
  Built b;
  core::Rng rng(42);
  b.members = graph::add_samples(b.roadmap, 0, space, samples, rng, {}, threads);
  b.rng_after = rng.next();
  const graph::LayerIndex index(b.roadmap, b.members, graph::heading_weight(type));
  graph::join_k_nearest(b.roadmap, index, 10, type, {}, threads);
  if (check) graph::check_motions(b.roadmap, {&space}, 0.1, {}, threads);
  return b;
}

auto edges_of(const Roadmap& r) {
  std::vector<std::tuple<VertexId, VertexId, double, graph::Verdict>> out;
  for (const graph::Edge e : r.edges()) out.emplace_back(r.source(e), r.target(e), r.edge(e).weight, r.verdict(e));
  return out;
}

TEST(Prm, ParallelConstructionIsIdenticalToSerial) {
  const geometry::World w = cluttered_world();
  const geometry::FreeSpace space(w, truck());
  const Built one = build(space, truck(), 6000, 1, true);
  const Built two = build(space, truck(), 6000, 2, true);
  ASSERT_EQ(one.roadmap.num_vertices(), 6000u);
  ASSERT_EQ(two.roadmap.num_vertices(), one.roadmap.num_vertices());
  for (VertexId v = 0; v < one.roadmap.num_vertices(); ++v) {
    EXPECT_EQ(one.roadmap.vertex(v).pose.x, two.roadmap.vertex(v).pose.x);
    EXPECT_EQ(one.roadmap.vertex(v).pose.theta, two.roadmap.vertex(v).pose.theta);
  }
  EXPECT_EQ(edges_of(one.roadmap), edges_of(two.roadmap));
  EXPECT_EQ(one.rng_after, two.rng_after);
  const auto verdicts = edges_of(one.roadmap);
  const auto invalid = std::count_if(verdicts.begin(), verdicts.end(),
                                     [](const auto& e) { return std::get<3>(e) == graph::Verdict::invalid; });
  EXPECT_GT(invalid, 0);  // the obstacles and the river refuse some motions
  EXPECT_LT(invalid, static_cast<long>(verdicts.size()) / 2);
}

TEST(Prm, JoiningAllAtOnceEqualsJoiningOneMemberAfterAnother) {
  const geometry::World w = cluttered_world();
  const geometry::FreeSpace space(w, truck());
  Roadmap at_once, one_by_one;
  for (Roadmap* r : {&at_once, &one_by_one}) {
    core::Rng rng(11);
    const auto members = graph::add_samples(*r, 0, space, 3000, rng, {}, 1);
    r->add_motion(members[0], members[1], 1.0);  // joined before, as a tile's own edges are
    const graph::LayerIndex index(*r, members, graph::heading_weight(truck()));
    if (r == &at_once) {
      graph::join_k_nearest(*r, index, 10, truck(), {}, 2);
    } else {
      for (const VertexId v : members) graph::join_to_layer(*r, index, v, 10, truck());
    }
  }
  EXPECT_EQ(edges_of(at_once), edges_of(one_by_one));
  for (VertexId v = 0; v < at_once.num_vertices(); ++v)
    EXPECT_EQ(at_once.out_edges(v).size(), one_by_one.out_edges(v).size());
}

// A car's neighbours are those its curves reach soonest: with no more
// members than it looks at, exactly the k least motion durations (ties by
// member order), whatever their distance in SE(2).
RC_GTEST_PROP(LayerIndexByMotion, AreTheMembersTheCarReachesSoonest, ()) {
  geometry::AgentType car = truck();
  car.kinematics = {*rc::gen::element(geometry::MotionModel::dubins, geometry::MotionModel::reeds_shepp),
                    *rc::gen::inRange(1, 8) * 1.0};
  const std::size_t k = static_cast<std::size_t>(*rc::gen::inRange(1, 6));
  const int n = *rc::gen::inRange(1, static_cast<int>(graph::LayerIndex::kMotionCandidates * k) + 1);
  Roadmap r;
  std::vector<VertexId> members;
  const auto pose = [] {
    return geometry::Pose2{*rc::gen::inRange(0, 400) / 10.0, *rc::gen::inRange(0, 400) / 10.0,
                           *rc::gen::inRange(-314, 315) / 100.0};
  };
  for (int i = 0; i < n; ++i) {
    graph::VertexData d;
    d.layer = 0;
    d.pose = pose();
    members.push_back(r.add_vertex(d));
  }
  const graph::LayerIndex index(r, members, graph::heading_weight(car), &car);
  const geometry::Pose2 from = pose();
  std::vector<std::pair<double, VertexId>> all;
  for (const VertexId v : members) all.emplace_back(geometry::motion_duration(car, from, r.vertex(v).pose), v);
  std::sort(all.begin(), all.end());
  std::vector<VertexId> expected;
  for (std::size_t j = 0; j < std::min(k, all.size()); ++j) expected.push_back(all[j].second);
  RC_ASSERT(index.nearest(from, k) == expected);
}

TEST(Prm, SamplesAreThoseOfOneThreadDrawingInOrderAndLeaveTheGeneratorWhereItWould) {
  const geometry::World w = cluttered_world();
  const geometry::FreeSpace space(w, boat());  // water only: most draws of the bounds would fail
  core::Rng serial(7);
  std::vector<std::pair<double, double>> expected;
  for (int i = 0; i < 3000; ++i) {
    const auto pose = space.sample_valid_pose(serial);
    ASSERT_TRUE(pose);
    expected.emplace_back(pose->x, pose->theta);
  }
  core::Rng parallel(7);
  Roadmap r;
  const auto ids = graph::add_samples(r, 1, space, 3000, parallel, {}, 2);
  std::vector<std::pair<double, double>> got;
  for (const VertexId v : ids) {
    got.emplace_back(r.vertex(v).pose.x, r.vertex(v).pose.theta);
    EXPECT_EQ(r.vertex(v).layer, 1);
  }
  // The same poses, in Morton order rather than draw order.
  EXPECT_NE(got, expected);
  std::sort(got.begin(), got.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(got, expected);
  EXPECT_EQ(parallel.next(), serial.next());
}

TEST(Prm, MortonOrderKeepsConsecutiveVerticesClose) {
  const geometry::World w = river_world();
  const geometry::FreeSpace space(w, truck());
  Roadmap r;
  core::Rng rng(3);
  const auto ids = graph::add_samples(r, 0, space, 4000, rng, {}, 1);
  double consecutive = 0.0;
  for (std::size_t i = 1; i < ids.size(); ++i)
    consecutive += (r.vertex(ids[i]).pose.position() - r.vertex(ids[i - 1]).pose.position()).norm();
  // Draw order would step about a third of the world (~40 m) each time.
  EXPECT_LT(consecutive / static_cast<double>(ids.size() - 1), 3.0);
}

TEST(Prm, EagerChecksAgreeWithTheFreeSpace) {
  const geometry::World w = cluttered_world();
  const geometry::FreeSpace space(w, truck());
  Built b = build(space, truck(), 800, 2, true);
  for (const graph::Edge e : b.roadmap.edges()) {
    const auto& a = b.roadmap.vertex(b.roadmap.source(e)).pose;
    const auto& c = b.roadmap.vertex(b.roadmap.target(e)).pose;
    EXPECT_EQ(b.roadmap.verdict(e) == graph::Verdict::valid, space.is_motion_valid(a, c, 0.1));
    EXPECT_EQ(b.roadmap.usable(e), b.roadmap.verdict(e) == graph::Verdict::valid);
  }
  EXPECT_EQ(graph::check_motions(b.roadmap, {&space}, 0.1), 0u);  // nothing left unchecked
}

TEST(Prm, SamplingStopsWhereNothingFits) {
  const geometry::World w = river_world();
  const geometry::AgentType barge{"barge", {"water"}, geometry::BoxFootprint{12.0, 11.0}, 1.0, 1.0};
  const geometry::FreeSpace space(w, barge);  // 12 x 11 m never fits a 10 m river
  Roadmap r;
  core::Rng rng(1);
  EXPECT_TRUE(graph::add_samples(r, 0, space, 50, rng, {}, 2).empty());
}

TEST(Roadmap, UsableFollowsVerdictsAndForbidding) {
  Roadmap r;
  graph::VertexData d;
  const VertexId a = r.add_vertex(d), b = r.add_vertex(d), c = r.add_vertex(d);
  const auto m = r.add_motion(a, b, 1.5);
  graph::EdgeData task;
  task.kind = graph::EdgeKind::task;
  const graph::Edge t = r.add_edge(b, c, task);
  ASSERT_EQ(r.num_edges(), 3u);
  EXPECT_TRUE(r.joined(a, b));
  EXPECT_TRUE(r.joined(b, a));
  EXPECT_FALSE(r.joined(a, c));
  const graph::Edge ab = r.motion_edge(m);
  EXPECT_EQ(r.source(ab), a);
  EXPECT_EQ(r.target(ab), b);
  EXPECT_EQ(r.edge(ab).weight, 1.5);
  EXPECT_TRUE(r.usable(ab));
  r.set_verdict(m, graph::Verdict::invalid);
  EXPECT_FALSE(r.usable(ab));
  EXPECT_FALSE(r.usable(graph::Edge{ab.id + 1}));  // the reverse direction shares the verdict
  r.set_verdict(m, graph::Verdict::valid);
  EXPECT_TRUE(r.usable(ab));
  r.forbid(t);
  EXPECT_FALSE(r.usable(t));
  EXPECT_TRUE(r.edge(t).forbidden);
  r.allow(t);
  EXPECT_TRUE(r.usable(t));
  EXPECT_EQ(graph::motion_components(r)[b], a);
  EXPECT_EQ(graph::motion_components(r)[c], c);  // a task edge joins no component
}

TEST(Roadmap, RewindRemovesWhatCameSinceAndKeepsWhatWasLearnt) {
  Roadmap r;
  graph::VertexData d;
  const VertexId a = r.add_vertex(d), b = r.add_vertex(d);
  const auto old_motion = r.add_motion(a, b, 1.0);
  graph::EdgeData task;
  task.kind = graph::EdgeKind::task;
  const graph::Edge kept_forbidden = r.add_edge(a, b, task);
  const graph::Edge kept_allowed = r.add_edge(b, a, task);
  r.forbid(kept_forbidden);
  const Roadmap::Mark mark = r.mark();

  const VertexId c = r.add_vertex(d);
  r.add_motion(a, c, 2.0);
  r.add_edge(c, b, task);
  r.forbid(kept_allowed);
  r.allow(kept_forbidden);
  r.set_verdict(old_motion, graph::Verdict::invalid);  // learnt since: kept
  r.rewind(mark);

  EXPECT_EQ(r.num_vertices(), 2u);
  EXPECT_EQ(r.num_edges(), 4u);
  EXPECT_EQ(r.num_motions(), 1u);
  EXPECT_EQ(r.out_edges(a).size(), 2u);  // the motion to b and the task edge
  EXPECT_EQ(r.out_edges(b).size(), 2u);
  EXPECT_FALSE(r.joined(a, c));
  EXPECT_FALSE(r.usable(kept_forbidden));
  EXPECT_TRUE(r.usable(kept_allowed));
  EXPECT_EQ(r.verdict(r.motion_edge(old_motion)), graph::Verdict::invalid);
  EXPECT_EQ(r.add_vertex(d), 2u);  // ids continue from the mark
}

// A session's task nodes, once no task will use them: detached, no edge
// leads to or from them, one-way edges into them included, and components
// no longer join through them; their data stays, and a rewind past them
// leaves the roadmap as it was.
TEST(Roadmap, DetachedVerticesAreInNoSearchAndJoinNothing) {
  Roadmap r;
  graph::VertexData d;
  const VertexId a = r.add_vertex(d), b = r.add_vertex(d);
  const Roadmap::Mark mark = r.mark();
  graph::VertexData pose = d;
  pose.pose = {3.0, 4.0, 0.0};
  const VertexId c = r.add_vertex(pose), e = r.add_vertex(d);
  r.add_motion(a, c, 1.0);          // both ways
  r.add_motion(c, b, 1.0);          // a and b join only through c
  r.add_one_way_motion(e, c, 1.0);  // a car's curve into c
  graph::EdgeData task;
  task.kind = graph::EdgeKind::task;
  r.add_edge(c, e, task);
  ASSERT_EQ(graph::motion_components(r)[a], graph::motion_components(r)[b]);
  const auto revision = r.revision();

  r.detach({c});
  EXPECT_TRUE(r.detached(c));
  EXPECT_FALSE(r.detached(a));
  EXPECT_TRUE(r.out_edges(c).empty());
  EXPECT_FALSE(r.joined(a, c));
  EXPECT_FALSE(r.joined(b, c));
  EXPECT_FALSE(r.joined(e, c));  // the one-way edge, found from its target
  EXPECT_TRUE(r.out_edges(a).empty());
  EXPECT_NE(r.revision(), revision);
  EXPECT_NE(graph::motion_components(r)[a], graph::motion_components(r)[b]);
  for (const graph::Edge edge : r.edges()) EXPECT_FALSE(r.usable(edge));  // every edge here touches c
  EXPECT_EQ(r.vertex(c).pose.x, 3.0);                                     // paths through it can still be read
  EXPECT_TRUE(std::isinf(graph::distances_from(r, a)[b]));
  EXPECT_TRUE(std::isinf(graph::distances_from(r, e)[c]));

  r.rewind(mark);
  EXPECT_EQ(r.num_vertices(), 2u);
  EXPECT_FALSE(r.detached(a));
  EXPECT_EQ(r.add_vertex(d), 2u);
  EXPECT_FALSE(r.detached(2));  // a new vertex at a detached one's id is not detached
}

// Compacting after a detach: the dropped edges leave the arrays, the rest
// keep their ends, weights, verdicts and order under lower ids, and a mark
// from before the dropped edges still rewinds, while one after them says so.
TEST(Roadmap, CompactingDropsDetachedEdgesAndRenumbersTheRest) {
  Roadmap r;
  graph::VertexData d;
  const VertexId a = r.add_vertex(d), b = r.add_vertex(d);
  const std::uint32_t ab = r.add_motion(a, b, 1.0);  // edges 0, 1
  const Roadmap::Mark built = r.mark();
  const VertexId c = r.add_vertex(d), e = r.add_vertex(d);
  const std::uint32_t ac = r.add_motion(a, c, 2.0);  // edges 2, 3: dropped
  const std::uint32_t be = r.add_motion(b, e, 3.0);  // edges 4, 5: become 2, 3
  r.set_verdict(be, graph::Verdict::invalid);
  graph::EdgeData task;
  task.kind = graph::EdgeKind::task;
  task.weight = 4.0;
  r.add_edge(e, a, task);  // edge 6: becomes 4
  const Roadmap::Mark later = r.mark();

  r.detach({c});
  const std::vector<std::uint32_t> to = r.compact();
  ASSERT_EQ(to.size(), 7u);
  EXPECT_EQ(to[1], 1u);
  EXPECT_EQ(to[2], graph::kNone);
  EXPECT_EQ(to[3], graph::kNone);
  EXPECT_EQ(to[4], 2u);
  EXPECT_EQ(to[6], 4u);
  EXPECT_EQ(r.num_edges(), 5u);
  EXPECT_EQ(r.motion_edge(ac).id, graph::kNone);
  EXPECT_EQ(r.motion_edge(be).id, 2u);
  EXPECT_EQ(r.motion_edge(ab).id, 0u);
  r.set_verdict(ac, graph::Verdict::valid);  // a dropped motion: nothing to flag
  // Every out-entry names an edge with its ends and weight.
  for (VertexId v = 0; v < r.num_vertices(); ++v)
    for (const auto& o : r.out_edges(v)) {
      EXPECT_EQ(r.source(o.edge), v);
      EXPECT_EQ(r.target(o.edge), o.target);
      EXPECT_EQ(r.edge(o.edge).weight, o.weight);
    }
  EXPECT_EQ(r.out_edges(a).size(), 1u);  // to b; c's edge is gone
  EXPECT_EQ(r.verdict(graph::Edge{2}), graph::Verdict::invalid);
  EXPECT_FALSE(r.usable(graph::Edge{2}));
  EXPECT_TRUE(r.usable(graph::Edge{4}));
  EXPECT_EQ(r.edge(graph::Edge{4}).weight, 4.0);
  EXPECT_TRUE(r.compact() == std::vector<std::uint32_t>({0, 1, 2, 3, 4}));  // nothing more to drop

  EXPECT_THROW(r.rewind(later), UsageError);
  r.rewind(built);
  EXPECT_EQ(r.num_vertices(), 2u);
  EXPECT_EQ(r.num_edges(), 2u);
  EXPECT_TRUE(r.joined(a, b));
  EXPECT_TRUE(r.joined(b, a));
}

TEST(Roadmap, MemoryIsAFewDozenBytesAnEdgeVerticesIncluded) {
  const geometry::World w = river_world();
  const geometry::FreeSpace space(w, truck());
  const Built b = build(space, truck(), 20000, 2, false);
  const double per_edge = static_cast<double>(b.roadmap.memory_bytes()) / static_cast<double>(b.roadmap.num_edges());
  // Edge data, ends, out-entry and flag are 41 bytes; a vertex with its
  // out-list, shared by about 13 edges, adds about 20.
  EXPECT_GT(per_edge, 41.0);
  EXPECT_LT(per_edge, 70.0);
  EXPECT_EQ(sizeof(graph::EdgeData), 24u);
  EXPECT_EQ(sizeof(graph::VertexData), 48u);
}

}  // namespace
}  // namespace itplan::test
