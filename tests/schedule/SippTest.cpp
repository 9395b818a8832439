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

}  // namespace
}  // namespace itplan::schedule
