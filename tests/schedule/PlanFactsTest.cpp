// The facts every reader of a schedule takes from schedule/PlanFacts.hpp:
// how long it lasts, who holds a payload when, where it is at a hand-off.
#include <itplan/schedule/PlanFacts.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace itplan::test {
namespace {

using geometry::Point2;

// A truck drives the crate east and hands it over at x = 10 to a boat, which
// takes it to x = 20 and then moves on to x = 25 without it.
schedule::Schedule handed_over() {
  schedule::Schedule s;
  schedule::Trajectory truck(0.0, {0, 0, 0});
  truck.append(2.0, {2, 0, 0});    // the pickup at 2 s
  truck.append(10.0, {10, 0, 0});  // at its interaction pose
  truck.append(14.0, {10, 0, 0});  // the hand-off, 10 s to 14 s
  schedule::Trajectory boat(0.0, {12, 0, 3.14159});
  boat.append(14.0, {12, 0, 3.14159});
  boat.append(22.0, {20, 0, 0});  // the dropoff at 22 s
  boat.append(30.0, {25, 0, 0});
  s.robots = {truck, boat, schedule::Trajectory()};  // a third robot never planned
  s.events = {{.time = 2.0, .task = 0, .kind = schedule::EventKind::pickup, .robot = 0},
              {.time = 10.0,
               .task = 0,
               .kind = schedule::EventKind::handoff,
               .robot = 0,
               .to = 1,
               .duration = 4.0,
               .placement = 0},
              {.time = 22.0, .task = 0, .kind = schedule::EventKind::dropoff, .robot = 1}};
  s.makespan = 22.0;
  return s;
}

TEST(PlanFacts, TheHorizonIsTheLastThingThatHappens) {
  schedule::Schedule s = handed_over();
  EXPECT_DOUBLE_EQ(schedule::horizon(s), 30.0);  // the boat moves on after the makespan
  s.robots[1] = schedule::Trajectory(0.0, {12, 0, 0});
  s.events.push_back(
      {.time = 25.0, .task = 1, .kind = schedule::EventKind::handoff, .robot = 0, .to = 1, .duration = 6.0});
  EXPECT_DOUBLE_EQ(schedule::horizon(s), 31.0);  // a hand-off lasts its duration
  EXPECT_DOUBLE_EQ(schedule::horizon(schedule::Schedule{}), 0.0);
}

TEST(PlanFacts, EachRobotHoldsThePayloadAloneBetweenItsEvents) {
  const std::vector<schedule::Holding> h = schedule::holdings(handed_over());
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].robot, 0);
  EXPECT_DOUBLE_EQ(h[0].from, 2.0);
  EXPECT_DOUBLE_EQ(h[0].to, 10.0);  // to the hand-off's start
  EXPECT_EQ(h[1].robot, 1);
  EXPECT_DOUBLE_EQ(h[1].from, 14.0);  // from its end
  EXPECT_DOUBLE_EQ(h[1].to, 22.0);
}

TEST(PlanFacts, DuringAHandOffThePayloadIsMidwayBetweenTheRobots) {
  const schedule::Schedule s = handed_over();
  const auto at = [&](double t) { return schedule::payload_position(s, 0, t, {1, 0}); };
  EXPECT_TRUE(at(1.0).isApprox(Point2(1, 0)));    // waiting at its start
  EXPECT_TRUE(at(6.0).isApprox(Point2(6, 0)));    // on the truck
  EXPECT_TRUE(at(10.0).isApprox(Point2(11, 0)));  // the hand-off begins: between x = 10 and 12
  EXPECT_TRUE(at(12.0).isApprox(Point2(11, 0)));
  EXPECT_TRUE(at(14.0).isApprox(Point2(12, 0)));  // the boat's from the hand-off's end
  EXPECT_TRUE(at(18.0).isApprox(Point2(16, 0)));
  EXPECT_TRUE(at(26.0).isApprox(Point2(20, 0)));  // put down at 20; the boat moved on
  EXPECT_TRUE(schedule::payload_position(s, 7, 26.0, {3, 3}).isApprox(Point2(3, 3)));  // a task without events
}

TEST(PlanFacts, EventTimesAreTheFirstOfTheirKindOrMinusOne) {
  const schedule::Schedule s = handed_over();
  EXPECT_DOUBLE_EQ(schedule::event_time(s, 0, schedule::EventKind::pickup), s.events.front().time);
  EXPECT_DOUBLE_EQ(schedule::event_time(s, 0, schedule::EventKind::dropoff), s.events.back().time);
  EXPECT_EQ(schedule::event_time(s, 7, schedule::EventKind::dropoff), -1.0);
}

// One sampling grid for every reader: every step from 0, and the horizon
// itself unless the grid is within a billionth of a step of it.
TEST(PlanFacts, SampleTimesAreEveryStepAndTheHorizon) {
  using V = std::vector<double>;
  EXPECT_EQ(schedule::sample_times(2.0, 0.5), (V{0.0, 0.5, 1.0, 1.5, 2.0}));
  EXPECT_EQ(schedule::sample_times(2.2, 0.5), (V{0.0, 0.5, 1.0, 1.5, 2.0, 2.2}));
  EXPECT_EQ(schedule::sample_times(2.0 - 1e-12, 0.5), (V{0.0, 0.5, 1.0, 1.5, 2.0}));  // the grid's 2.0 stands for it
  EXPECT_EQ(schedule::sample_times(0.0, 0.5), (V{0.0}));
  EXPECT_EQ(schedule::sample_times(0.3, 1.0), (V{0.0, 0.3}));
  for (const double h : {0.0, 0.3, 2.0, 2.2, 1e4 + 0.05})
    for (const double step : {0.1, 0.5, 1.0 / 3})
      EXPECT_EQ(schedule::sample_count(h, step), schedule::sample_times(h, step).size()) << h << " " << step;
}

}  // namespace
}  // namespace itplan::test
