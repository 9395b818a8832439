// One robot's leg around another's reservation (schedule/Sipp.hpp): waiting
// for the way to clear, and giving up early on a leg wanted only by a time.
#include <itplan/schedule/Sipp.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace itplan::schedule {
namespace {

// A road (0, 0) - (5, 0) - (10, 0) with a side place at (5, 30). Robot 0
// stands on the road's middle until t = 20, then leaves for the side place
// and stays there; robot 1 carries along the road from t = 0.
struct Road {
  graph::Roadmap roadmap;
  geometry::AgentType type{"cart", {"land"}, geometry::CircleFootprint{0.5}, 1.0, 1.0};
  std::vector<Mover> movers{{geometry::CircleFootprint{0.5}, 0.5, 1.5}, {geometry::CircleFootprint{0.5}, 0.5, 1.5}};
  Reservations table{movers, {{5, 0, 0}, {0, 0, 0}}, schedule_time_step(movers, 0.1)};
  std::vector<geometry::FreeSpace> spaces;  // every edge is known valid: nothing to check
  graph::EdgeValidator validator{spaces, 0.1};

  Road() {
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {5.0, 0.0}, {10.0, 0.0}, {5.0, 30.0}}) {
      graph::VertexData d;
      d.layer = 0;
      d.pose = {x, y, 0};
      roadmap.add_vertex(d);
    }
    for (const auto& [a, b] : {std::pair{0u, 1u}, {1u, 2u}, {1u, 3u}}) {
      const double length = std::hypot(roadmap.vertex(a).pose.x - roadmap.vertex(b).pose.x,
                                       roadmap.vertex(a).pose.y - roadmap.vertex(b).pose.y);
      roadmap.set_verdict(roadmap.add_motion(a, b, length), graph::Verdict::valid);
    }
    Trajectory stands(0.0, {5, 0, 0});
    stands.append(20.0, {5, 0, 0});
    stands.append(50.0, {5, 30, 0});
    table.reserve(0, stands);
  }

  LegResult leg(double arrive_by) {
    LegRequest r;
    r.view.robot = 1;
    r.type = &type;
    r.start = 0;
    r.carry = {0, 1, 2};
    r.park = false;
    r.arrive_by = arrive_by;
    return plan_leg(roadmap, table, r, validator, {});
  }
};

TEST(Sipp, ACarryWaitsUntilTheRobotOnItsPathHasLeft) {
  Road road;
  const LegResult leg = road.leg(std::numeric_limits<double>::infinity());
  ASSERT_TRUE(leg.found);
  // Robot 0 is within a metre of the road's middle until it is about 1 m up the side road.
  EXPECT_GT(leg.exit, 20.0 + 10.0 * (1.0 / 30.0));
  EXPECT_LT(leg.exit, 30.0);
}

TEST(Sipp, ALegWantedByATimeItCannotKeepFailsWithoutSearchingEverything) {
  Road road;
  const LegResult best = road.leg(std::numeric_limits<double>::infinity());
  ASSERT_TRUE(best.found);
  // By the time the best leg arrives: the same leg.
  const LegResult in_time = road.leg(best.exit);
  ASSERT_TRUE(in_time.found);
  EXPECT_EQ(in_time.exit, best.exit);
  EXPECT_EQ(in_time.trajectory.points().size(), best.trajectory.points().size());
  // A second earlier: none, found with fewer expansions than the best leg took.
  const LegResult too_early = road.leg(best.exit - 1.0);
  EXPECT_FALSE(too_early.found);
  EXPECT_LT(too_early.expansions, best.expansions);
}

// A 20 x 20 grid, 2 m apart, where robot 1 starts in a corner long before
// the payload is ready at (20, 20) and carries it on east, where robot 0
// stands until t = 130: the taking over is in time, the carry is not.
struct EarlyReceiver {
  graph::Roadmap roadmap;
  geometry::AgentType type{"cart", {"land"}, geometry::CircleFootprint{0.5}, 1.0, 1.0};
  std::vector<Mover> movers{{geometry::CircleFootprint{0.5}, 0.5, 1.5}, {geometry::CircleFootprint{0.5}, 0.5, 1.5}};
  Reservations table{movers, {{22, 20, 0}, {0, 0, 0}}, schedule_time_step(movers, 0.1)};
  std::vector<geometry::FreeSpace> spaces;
  graph::EdgeValidator validator{spaces, 0.1};
  static graph::VertexId at(int i, int j) { return static_cast<graph::VertexId>(20 * i + j); }

  EarlyReceiver() {
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        graph::VertexData d;
        d.layer = 0;
        d.pose = {2.0 * i, 2.0 * j, 0};
        roadmap.add_vertex(d);
      }
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        if (i + 1 < 20) roadmap.set_verdict(roadmap.add_motion(at(i, j), at(i + 1, j), 2.0), graph::Verdict::valid);
        if (j + 1 < 20) roadmap.set_verdict(roadmap.add_motion(at(i, j), at(i, j + 1), 2.0), graph::Verdict::valid);
      }
    Trajectory stands(0.0, {22, 20, 0});
    stands.append(130.0, {22, 20, 0});
    stands.append(170.0, {22, 60, 0});
    table.reserve(0, stands);
  }

  LegResult leg() {
    LegRequest r;
    r.view.robot = 1;
    r.type = &type;
    r.start = at(0, 0);
    r.carry = {at(10, 10), at(11, 10), at(12, 10)};
    r.ready = 100.0;
    r.park = false;
    return plan_leg(roadmap, table, r, validator, {});
  }
};

TEST(Sipp, AReceiverInTimeWhoseCarryIsHeldUpDoesNotSearchEveryPlaceItCouldWaitAt) {
  EarlyReceiver w;
  const LegResult leg = w.leg();
  ASSERT_TRUE(leg.found);
  EXPECT_DOUBLE_EQ(leg.handoff, 100.0);
  // It comes to (22, 20) once robot 0 is a metre up its way north (after
  // t = 131), and to the carry's end 2 s later.
  EXPECT_GT(leg.exit, 133.0);
  EXPECT_LT(leg.exit, 136.0);
  // Every one of the grid's 400 places is in time for the payload (the
  // farthest is 76 s away): all tie for A*, but once the payload is taken
  // over as soon as it can be, none of them can do better. The straight way
  // to it is 20 places, the carry a few states of waiting.
  EXPECT_LT(leg.expansions, 60);
}

}  // namespace
}  // namespace itplan::schedule
