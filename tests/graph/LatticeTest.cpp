// The state lattice of a car type: primitives that are the type's own
// curves between lattice poses, ways that are valid motions from the start
// to a target, and "none" only where the car truly cannot go (a channel
// narrower than its U-turn that a car facing its dead end cannot leave
// without reversing).
#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Lattice.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

geometry::AgentType car_boat(geometry::MotionModel model, double radius) {
  geometry::AgentType t{"boat", {"water"}, geometry::BoxFootprint{3.0, 1.2}, 2.0, 0.5};
  t.kinematics.model = model;
  t.kinematics.turning_radius = radius;
  return t;
}

// Open water 60 x 30 m.
geometry::World open_water() {
  geometry::World w;
  w.bounds = {0, 0, 60, 30};
  w.default_terrain = "water";
  return w;
}

// A basin 60 x 30 m and, north of it, a channel 6 m wide (x 27..33) that
// ends at y = 60: narrower than a U-turn of 4 m radius with a 3 m boat.
geometry::World dead_end_channel() {
  geometry::World w;
  w.bounds = {0, 0, 60, 60};
  w.default_terrain = "land";
  w.terrain.push_back({"water", {{0, 0}, {60, 0}, {60, 30}, {33, 30}, {33, 60}, {27, 60}, {27, 30}, {0, 30}}, {}});
  return w;
}

bool drives(const geometry::FreeSpace& space, const std::vector<geometry::Pose2>& poses) {
  for (std::size_t i = 1; i < poses.size(); ++i)
    if (!space.is_motion_valid(poses[i - 1], poses[i], 0.1)) return false;
  return true;
}

TEST(Lattice, ItsPrimitivesAreTheTypesCurvesBetweenLatticePosesNoneSplitAtNoCost) {
  for (const auto model : {geometry::MotionModel::dubins, geometry::MotionModel::reeds_shepp}) {
    const geometry::AgentType type = car_boat(model, 4.0);
    const geometry::FreeSpace space(open_water(), type);
    const graph::Lattice lattice(space, 0.1);
    EXPECT_EQ(lattice.spacing(), 2.0);
    EXPECT_EQ(lattice.headings(), 16);
    const double h = lattice.spacing();
    const auto at = [&](int di, int dj, int k) {
      return geometry::Pose2{di * h, dj * h, geometry::wrap_angle(2 * std::numbers::pi * k / 16)};
    };
    bool one_step_ahead = false;
    for (int k = 0; k < 16; ++k) {
      ASSERT_FALSE(lattice.primitives(k).empty());
      for (const graph::LatticePrimitive& p : lattice.primitives(k)) {
        const geometry::Pose2 from = at(0, 0, k), to = at(p.di, p.dj, p.to);
        EXPECT_NEAR(p.duration, geometry::motion_duration(type, from, to), 1e-9);
        EXPECT_LE(geometry::motion_curve(type, from, to).length(), lattice.reach() + 1e-9);
        one_step_ahead |= k == 0 && p.di == 1 && p.dj == 0 && p.to == 0;
        // No two primitives make this one at no more time.
        for (const graph::LatticePrimitive& a : lattice.primitives(k))
          for (const graph::LatticePrimitive& b : lattice.primitives(a.to)) {
            if (a.di + b.di != p.di || a.dj + b.dj != p.dj || b.to != p.to) continue;
            EXPECT_GT(a.duration + b.duration, p.duration * (1 + 1e-9));
          }
      }
    }
    EXPECT_TRUE(one_step_ahead);
  }
}

RC_GTEST_PROP(LatticeProperties, InOpenWaterEveryPoseReachesEveryOtherByValidMotions, ()) {
  const geometry::AgentType type = car_boat(geometry::MotionModel::dubins, 4.0);
  const geometry::FreeSpace space(open_water(), type);
  const graph::Lattice lattice(space, 0.1);
  // At least a turning diameter and a boat from every shore: room for any loop.
  const auto pose = [] {
    const double x = *rc::gen::inRange(12, 49), y = *rc::gen::inRange(11, 20);
    return geometry::Pose2{x, y, *rc::gen::inRange(-314, 315) / 100.0};
  };
  const geometry::Pose2 from = pose(), to = pose();
  const std::vector<geometry::Pose2> targets{to};
  const graph::LatticeWay way = lattice.way_from(from, targets);
  RC_ASSERT(way.outcome == graph::LatticeOutcome::found);
  RC_ASSERT(way.poses.front() == from);
  RC_ASSERT(way.poses.back() == to);
  RC_ASSERT(drives(space, way.poses));
  // Searched backward from the target, the same time.
  const std::vector<geometry::Pose2> sources{from};
  const graph::LatticeWay back = lattice.way_to(sources, to);
  RC_ASSERT(back.outcome == graph::LatticeOutcome::found);
  RC_ASSERT(back.poses.front() == from && back.poses.back() == to);
  RC_ASSERT(drives(space, back.poses));
  const auto time = [&](const std::vector<geometry::Pose2>& poses) {
    double t = 0;
    for (std::size_t i = 1; i < poses.size(); ++i) t += geometry::motion_duration(type, poses[i - 1], poses[i]);
    return t;
  };
  RC_ASSERT(std::abs(time(way.poses) - time(back.poses)) < 1e-6);
}

TEST(Lattice, ACarFacingTheDeadEndOfAChannelNarrowerThanItsTurnCannotLeaveButCanArrive) {
  const geometry::Pose2 inside{30, 50, std::numbers::pi / 2}, basin{30, 10, 0};
  const std::vector<geometry::Pose2> basin_only{basin}, inside_only{inside};
  const geometry::FreeSpace dubins(dead_end_channel(), car_boat(geometry::MotionModel::dubins, 4.0));
  const graph::Lattice forward_only(dubins, 0.1);
  const graph::LatticeWay out = forward_only.way_from(inside, basin_only);
  EXPECT_EQ(out.outcome, graph::LatticeOutcome::none);
  // Proving it expanded only the channel: states whose curves stay in it.
  EXPECT_GT(out.states, 0);
  EXPECT_LT(out.states, 2000);
  const graph::LatticeWay in = forward_only.way_to(basin_only, inside);
  ASSERT_EQ(in.outcome, graph::LatticeOutcome::found);
  EXPECT_TRUE(drives(dubins, in.poses));
  // Searched backward, what cannot reach the channel's end is never expanded.
  EXPECT_EQ(forward_only.way_to(inside_only, basin).outcome, graph::LatticeOutcome::none);

  // A car that reverses backs out.
  const geometry::FreeSpace reeds_shepp(dead_end_channel(), car_boat(geometry::MotionModel::reeds_shepp, 4.0));
  const graph::Lattice both_ways(reeds_shepp, 0.1);
  const graph::LatticeWay backs_out = both_ways.way_from(inside, basin_only);
  ASSERT_EQ(backs_out.outcome, graph::LatticeOutcome::found);
  EXPECT_TRUE(drives(reeds_shepp, backs_out.poses));
}

TEST(Lattice, ASearchThatRunsOutOfStatesProvesNothing) {
  const geometry::FreeSpace space(dead_end_channel(), car_boat(geometry::MotionModel::dubins, 4.0));
  const graph::Lattice small(space, 0.1, {.max_states = 10});
  const std::vector<geometry::Pose2> basin{{30, 10, 0}};
  const graph::LatticeWay way = small.way_to(basin, {30, 50, std::numbers::pi / 2});
  EXPECT_EQ(way.outcome, graph::LatticeOutcome::exhausted);
  EXPECT_TRUE(way.poses.empty());
}

}  // namespace
}  // namespace itplan::test
