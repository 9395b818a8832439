// The schedule of one carry past a robot standing on its route
// (schedule/Schedule.hpp): the robot moves off and the route is kept.
#include <itplan/schedule/Schedule.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace itplan::schedule {
namespace {

// A lane from (0, 0) to (20, 0), a vertex every 2 m, that bends up to
// (10, 1.5) at its middle, where a way as long bends down to (10, -1.5)
// beside it. Robot 0 carries along the lane from its west end; robot 1
// stands idle on the bend, or at (20, 6) off the lane.
struct Bend {
  graph::Roadmap roadmap;
  std::vector<geometry::AgentType> types{{"cart", {"land"}, geometry::CircleFootprint{0.5}, 1.0, 1.0}};
  std::vector<geometry::FreeSpace> spaces;  // every edge is known valid: nothing to check
  graph::EdgeValidator validator{spaces, 0.1};
  static constexpr graph::VertexId kBelow = 11, kAside = 12;

  Bend() {
    for (int i = 0; i <= 10; ++i) add({2.0 * i, i == 5 ? 1.5 : 0.0});
    add({10.0, -1.5});
    add({20.0, 6.0});
    for (graph::VertexId i = 0; i < 10; ++i) join(i, i + 1);
    join(4, kBelow);
    join(kBelow, 6);
    join(10, kAside);
  }
  void add(std::pair<double, double> at) {
    graph::VertexData d;
    d.layer = 0;
    d.pose = {at.first, at.second, 0};
    roadmap.add_vertex(d);
  }
  void join(graph::VertexId a, graph::VertexId b) {
    const auto& p = roadmap.vertex(a).pose;
    const auto& q = roadmap.vertex(b).pose;
    roadmap.set_verdict(roadmap.add_motion(a, b, std::hypot(p.x - q.x, p.y - q.y)), graph::Verdict::valid);
  }
  search::Subtask carry() const {
    search::Subtask s;
    s.type = 0;
    s.robot = 0;
    for (graph::VertexId i = 0; i <= 10; ++i) s.vertices.push_back(i);
    s.duration = 16.0 + 2.0 * std::hypot(2.0, 1.5);
    return s;
  }
};

TEST(Scheduler, ARobotStandingOnTheRouteMovesOffItAndTheRouteIsKept) {
  Bend w;
  const std::vector<std::string> names{"carrier", "idler"};
  Scheduler alone(w.roadmap, w.types, {0, 0}, {0, Bend::kAside}, 0.1, w.validator);
  ASSERT_FALSE(alone.add_task(0, {w.carry()}, names, {}).has_value());
  EXPECT_NEAR(alone.dropoff_of(0), w.carry().duration, 1e-6);
  EXPECT_EQ(alone.stats().ways.clear, 1);  // nobody stands on the route
  EXPECT_EQ(alone.stats().ways.given_way, 0);

  Scheduler scheduler(w.roadmap, w.types, {0, 0}, {0, 5}, 0.1, w.validator);
  const auto failure = scheduler.add_task(0, {w.carry()}, names, {});
  ASSERT_FALSE(failure.has_value()) << failure->message;
  // The way below the bend is as quick, but the idler is asked to move off
  // first (its short move found, the carry's leg is not searched again):
  // it gives way, and the carrier keeps to its lane, as soon as alone.
  EXPECT_EQ(scheduler.stats().give_ways, 1);
  // The carrier's leg is counted as the second way tried, no other.
  const LegWays& ways = scheduler.stats().ways;
  EXPECT_EQ(ways.given_way, 1);
  EXPECT_EQ(ways.clear + ways.around + ways.replanned + ways.slow_around + ways.dodged, 0);
  EXPECT_NEAR(scheduler.dropoff_of(0), alone.dropoff_of(0), 1e-9);
  const auto carried = scheduler.carried_of(0);
  ASSERT_EQ(carried.size(), 1u);
  EXPECT_EQ(carried[0], w.carry().vertices);
  const Schedule s = scheduler.schedule();
  const geometry::Pose2 idler = s.robots[1].end_pose();
  EXPECT_GT(std::hypot(idler.x - 10.0, idler.y - 1.5), 1.0);
}

}  // namespace
}  // namespace itplan::schedule
