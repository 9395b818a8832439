// The online session told what happens: robots late, down, up again, docks
// closed. Each answer is a plan the checker accepts, with the robots that
// must wait for the fault waiting and the work not begun planned again.
#include "Online.hpp"

#include <itplan/Error.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

namespace itplan::test {
namespace {

using planner::Status;
using schedule::EventKind;

// Who carries the task and when it is picked up and dropped off.
struct Carry {
  int robot;
  double pickup, dropoff;
};
Carry carry_of(const planner::PlanResult& plan, int task) {
  return {robot_of(plan, task), event_time(plan, task, EventKind::pickup), event_time(plan, task, EventKind::dropoff)};
}

// The names of the robots that carry the task, part by part.
std::vector<std::string> carriers_of(const Online& online, const planner::PlanResult& plan, int task) {
  std::vector<std::string> names;
  for (const auto& s : plan.tasks.at(task).subtasks) names.push_back(online.loaded.scenario.robots[s.robot].name);
  return names;
}

void expect_checked(const Online& online, const planner::PlanResult& result) {
  const CheckReport report = online.check(result);
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(SessionFaults, ABrokenRobotsTaskNotBegunGoesToAnother) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  // Near west, released later: west is to take it, and has not begun.
  const planner::PlanResult first = session.add({task("crate", 14, 30, 50, 50, 60.0)}, 0.0);
  ASSERT_EQ(first.status, Status::solved) << first.tasks[0].message;
  ASSERT_EQ(robot_of(first, 0), 0);
  const planner::PlanResult& after = session.robot_down(0, 5.0, std::nullopt);
  ASSERT_EQ(after.tasks[0].status, Status::solved) << after.tasks[0].message;
  EXPECT_EQ(robot_of(after, 0), 1);  // east
  EXPECT_TRUE(session.unavailable()[0]);
  EXPECT_TRUE(std::isinf(*session.down()[0]));
  // West stands where it broke down from then on.
  const geometry::Pose2 at = after.schedule.robots[0].at(5.0);
  for (const double t : {6.0, 50.0, 200.0}) EXPECT_EQ(after.schedule.robots[0].at(t), at);
  EXPECT_EQ(session.replannings().back().cause, "down");
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, APayloadOnARobotDownForGoodIsStrandedAndNamed) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  ASSERT_EQ(first.status, Status::solved);
  const auto [carrier, pickup, dropoff] = carry_of(first, 0);
  const double t = 0.5 * (pickup + dropoff);
  const planner::PlanResult& after = session.robot_down(carrier, t, std::nullopt);
  EXPECT_EQ(after.tasks[0].status, Status::stranded);
  ASSERT_TRUE(after.tasks[0].stranded);
  EXPECT_EQ(after.tasks[0].stranded->robot, carrier);
  EXPECT_EQ(after.tasks[0].stranded->since, t);
  EXPECT_NE(after.tasks[0].message.find("crate"), std::string::npos) << after.tasks[0].message;
  EXPECT_NE(after.tasks[0].message.find(online.loaded.scenario.robots[carrier].name), std::string::npos)
      << after.tasks[0].message;
  EXPECT_EQ(after.status, Status::stranded);
  EXPECT_LT(event_time(after, 0, EventKind::dropoff), 0.0);  // no events of a payload not delivered
  const nlohmann::json json = online.json(after);
  EXPECT_EQ(json["tasks"][0]["status"], "stranded");
  EXPECT_EQ(json["tasks"][0]["stranded"]["robot"], online.loaded.scenario.robots[carrier].name);
  // It cannot come back holding it.
  EXPECT_THROW(session.robot_up(carrier, t + 10.0), UsageError);
  // Other payloads are still delivered, by the other robot.
  const planner::PlanResult& more = session.add({task("drum", 60, 10, 20, 50, t + 1.0)}, t + 1.0);
  ASSERT_EQ(more.tasks[1].status, Status::solved) << more.tasks[1].message;
  EXPECT_NE(robot_of(more, 1), carrier);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, ABegunTaskWhosePayloadNoRobotTookYetIsPlannedAgainWithAnother) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("crate", 30, 30, 60, 50, 0.0)}, 0.0);
  const auto [carrier, pickup, dropoff] = carry_of(first, 0);
  ASSERT_GT(pickup, 4.0);
  ASSERT_GT(dropoff, pickup);
  // On its way to the pickup: begun, and committed.
  session.advance(2.0);
  ASSERT_TRUE(session.committed(0));
  const planner::PlanResult& after = session.robot_down(carrier, 3.0, std::nullopt);
  ASSERT_EQ(after.tasks[0].status, Status::solved) << after.tasks[0].message;
  EXPECT_NE(robot_of(after, 0), carrier);
  EXPECT_GT(event_time(after, 0, EventKind::dropoff), 0.0);
  session.finish();
  expect_checked(online, session.history());
}

// On the harbour, "east" goes truck1 -> boat2 -> truck3 (hand-offs at docks 2
// and 3); truck2 is the other truck on the east bank.
TEST(SessionFaults, APayloadWhoseNextCarrierBreaksDownForGoodGoesOnWithAnother) {
  for (const double down_at : {1.0, 52.0}) {  // before the payload is on the boat, and after
    SCOPED_TRACE(down_at);
    Online online(example("harbour"));
    planner::Session& session = *online.session;
    const planner::PlanResult first = session.add({task("east", 2, 2, 82, 2, 0.0)}, 0.0);
    ASSERT_EQ(first.status, Status::solved) << first.tasks[0].message;
    const auto robots = [&](const planner::PlanResult& r) { return carriers_of(online, r, 0); };
    ASSERT_EQ(robots(first), (std::vector<std::string>{"truck1", "boat2", "truck3"}));
    const double handoff = first.schedule.events[1].time;
    ASSERT_LT(handoff, 52.0);  // the payload is on the boat at 52 s
    const planner::PlanResult& after = session.robot_down(online.loaded.scenario.robot_index("truck3"), down_at, {});
    ASSERT_EQ(after.tasks[0].status, Status::solved) << after.tasks[0].message;
    EXPECT_EQ(robots(after), (std::vector<std::string>{"truck1", "boat2", "truck2"}));
    // What was carried stays as it was; one pickup, two hand-offs, one dropoff.
    std::vector<EventKind> kinds;
    for (const auto& e : after.schedule.events) kinds.push_back(e.kind);
    EXPECT_EQ(kinds,
              (std::vector<EventKind>{EventKind::pickup, EventKind::handoff, EventKind::handoff, EventKind::dropoff}));
    EXPECT_EQ(after.schedule.events[0].time, first.schedule.events[0].time);
    EXPECT_EQ(after.schedule.events[1].time, handoff);
    expect_checked(online, after);
    session.finish();
    expect_checked(online, session.history());
  }
}

TEST(SessionFaults, APayloadWhoseCarrierIsHeldUpOnItsWayGoesOnFromWhereItStands) {
  // "west" goes truck2 -> boat2 -> truck1; truck3 down for good at 110 s
  // stands in truck2's way to its dock while truck2 carries the payload.
  Online online(example("harbour"));
  planner::Session& session = *online.session;
  const auto index = [&](const char* name) { return online.loaded.scenario.robot_index(name); };
  const planner::PlanResult first = session.add(
      {task("east", 2, 2, 82, 2, 0.0), task("west", 95, 14, 5, 14, 0.0), task("north", 5, 50, 95, 45, 0.0)}, 0.0);
  ASSERT_EQ(first.status, Status::solved);
  const auto robots = [&](const planner::PlanResult& r, int k) { return carriers_of(online, r, k); };
  ASSERT_EQ(robots(first, 1), (std::vector<std::string>{"truck2", "boat2", "truck1"}));
  const double pickup = event_time(first, 1, EventKind::pickup);
  ASSERT_LT(pickup, 110.0);
  const planner::PlanResult& after = session.robot_down(index("truck3"), 110.0, {});
  ASSERT_EQ(after.tasks[1].status, Status::solved) << after.tasks[1].message;
  EXPECT_EQ(robots(after, 1), (std::vector<std::string>{"truck2", "boat1", "truck1"}));
  EXPECT_EQ(event_time(after, 1, EventKind::pickup), pickup);
  // Truck2 carried it as planned until the clock, and hands it over at another dock.
  const int truck2 = index("truck2");
  EXPECT_EQ(after.schedule.robots[truck2].at(110.0), first.schedule.robots[truck2].at(110.0));
  EXPECT_NE(after.tasks[1].subtasks[0].handoff->placement, first.tasks[1].subtasks[0].handoff->placement);
  // It carried it to a roadmap pose of its way, and on from there.
  const auto& was = first.tasks[1].subtasks[0].vertices;
  const auto& now = after.tasks[1].subtasks[0].vertices;
  std::size_t same = 0;
  while (same < was.size() && same < now.size() && was[same] == now[same]) ++same;
  EXPECT_GE(same, 1u);
  EXPECT_LT(same, was.size());
  expect_checked(online, after);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, APayloadThatFindsNoWayOnWaitsWithItsRobotAndSaysSo) {
  Online online(example("harbour"));
  planner::Session& session = *online.session;
  const auto index = [&](const char* name) { return online.loaded.scenario.robot_index(name); };
  ASSERT_EQ(session.add({task("east", 2, 2, 82, 2, 0.0)}, 0.0).status, Status::solved);
  session.robot_down(index("truck2"), 1.0, {});
  // No truck is left on the east bank to take it from the boat.
  const planner::PlanResult& after = session.robot_down(index("truck3"), 52.0, {});
  EXPECT_EQ(after.tasks[0].status, Status::unscheduled);
  EXPECT_NE(after.tasks[0].message.find("boat2"), std::string::npos) << after.tasks[0].message;
  EXPECT_TRUE(after.tasks[0].subtasks.empty());
  EXPECT_LT(event_time(after, 0, EventKind::pickup), 0.0);  // no events of a payload not delivered
  EXPECT_TRUE(session.unavailable()[index("boat2")]);
  // The boat stands with it at the dock from then on.
  const geometry::Pose2 at = after.schedule.robots[index("boat2")].at(60.0);
  EXPECT_EQ(after.schedule.robots[index("boat2")].at(500.0), at);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, ARobotDownForGoodHoldsUpOnlyThoseWhoseWayItBlocks) {
  // Three carts in a row along y = 30; the middle one breaks down where it stands.
  Online online(
      yard("  - {name: west, type: cart, start: [10, 30, 0]}\n"
           "  - {name: middle, type: cart, start: [50, 30, 0]}\n"
           "  - {name: north, type: cart, start: [50, 55, 0]}\n"));
  planner::Session& session = *online.session;
  // North's payload goes along the top, nowhere near the middle cart; west's straight through it.
  const planner::PlanResult first =
      session.add({task("top", 52, 55, 95, 55, 0.0), task("through", 12, 30, 90, 30, 0.0)}, 0.0);
  ASSERT_EQ(first.status, Status::solved);
  const planner::PlanResult& after = session.robot_down(1, 0.5, std::nullopt);
  EXPECT_EQ(after.tasks[0].status, Status::solved) << after.tasks[0].message;
  EXPECT_EQ(event_time(after, 0, EventKind::dropoff), event_time(first, 0, EventKind::dropoff));  // untouched
  EXPECT_EQ(after.tasks[1].status, Status::solved) << after.tasks[1].message;
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, ABreakdownThatEndsDelaysTheDeliveryByItsLength) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  const auto [carrier, pickup, dropoff] = carry_of(first, 0);
  const double t = 0.5 * (pickup + dropoff);
  const planner::PlanResult& after = session.robot_down(carrier, t, t + 20.0);
  ASSERT_EQ(after.tasks[0].status, Status::solved) << after.tasks[0].message;
  EXPECT_NEAR(event_time(after, 0, EventKind::dropoff), dropoff + 20.0, 1e-6);
  const geometry::Pose2 at = first.schedule.robots[carrier].at(t);
  EXPECT_EQ(after.schedule.robots[carrier].at(t + 19.0), at);
  EXPECT_FALSE(session.unavailable()[carrier]);
  // Down already: a second breakdown is refused.
  EXPECT_THROW(session.robot_down(carrier, t + 1.0, t + 5.0), UsageError);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, ALateRobotIsExecutedLateFromWhereItIs) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  const auto [carrier, pickup, dropoff] = carry_of(first, 0);
  // At the midpoint, it is where it was planned 8 s before.
  const double t = 0.5 * (pickup + dropoff);
  const geometry::Pose2 where = first.schedule.robots[carrier].at(t - 8.0);
  const planner::PlanResult& after = session.report(carrier, t, where);
  ASSERT_EQ(after.tasks[0].status, Status::solved);
  EXPECT_NEAR(event_time(after, 0, EventKind::dropoff), dropoff + 8.0, 0.2);
  const geometry::Pose2 now = after.schedule.robots[carrier].at(t);
  EXPECT_LT(std::hypot(now.x - where.x, now.y - where.y), 0.2);
  EXPECT_EQ(session.replannings().back().cause, "report");
  // On time: nothing moves.
  const double was = event_time(after, 0, EventKind::dropoff);
  const geometry::Pose2 on_time = after.schedule.robots[carrier].at(t + 2.0);
  EXPECT_EQ(event_time(session.report(carrier, t + 2.0, on_time), 0, EventKind::dropoff), was);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, AReportALittleAheadOrLateWithinTheToleranceChangesNothing) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  const auto [carrier, pickup, dropoff] = carry_of(first, 0);
  const double t = 0.5 * (pickup + dropoff);
  const std::uint64_t revision = session.revision();
  const std::size_t replannings = session.replannings().size();
  // Where it is planned 50 ms later: the clocks differ, the robot is on time.
  session.report(carrier, t, first.schedule.robots[carrier].at(t + 0.05));
  // 2 s late, within a tolerance of 3 s.
  EXPECT_THROW(session.set_late_tolerance(std::nan("")), UsageError);
  session.set_late_tolerance(3.0);
  EXPECT_EQ(session.late_tolerance(), 3.0);
  session.report(carrier, t + 1.0, first.schedule.robots[carrier].at(t - 1.0));
  EXPECT_EQ(session.revision(), revision);
  EXPECT_EQ(session.replannings().size(), replannings);
  EXPECT_EQ(event_time(session.plan(), 0, EventKind::dropoff), dropoff);
  // 5 s late is late: replanned.
  const planner::PlanResult& late = session.report(carrier, t + 2.0, first.schedule.robots[carrier].at(t - 3.0));
  EXPECT_GT(session.revision(), revision);
  EXPECT_EQ(session.replannings().back().cause, "report");
  EXPECT_NEAR(event_time(late, 0, EventKind::dropoff), dropoff + 5.0, 0.2);
  // Below the schedule's time step, the time step.
  session.set_late_tolerance(-1.0);
  EXPECT_GT(session.late_tolerance(), 0.0);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, AClosedDockSendsTheHandOffToAnother) {
  Online online(example("harbour"));
  planner::Session& session = *online.session;
  // Released later, so not begun when the dock closes.
  const planner::PlanResult first = session.add({task("east", 5, 30, 95, 30, 40.0)}, 0.0);
  ASSERT_EQ(first.status, Status::solved) << first.tasks[0].message;
  int used = -1;
  for (const auto& sub : first.tasks[0].subtasks)
    if (sub.handoff) {
      used = sub.handoff->placement;
      break;
    }
  ASSERT_GE(used, 0);
  const planner::PlanResult& after = session.close(used, 0.0, 2000.0);
  ASSERT_EQ(after.tasks[0].status, Status::solved) << after.tasks[0].message;
  for (const auto& sub : after.tasks[0].subtasks)
    if (sub.handoff) {
      EXPECT_NE(sub.handoff->placement, used);
    }
  for (const auto& e : after.schedule.events)
    if (e.kind == EventKind::handoff) {
      EXPECT_NE(e.placement, used);
    }
  ASSERT_EQ(session.closures().size(), 1u);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, AHandOffCommittedAtADockThatClosesWaitsForItToOpen) {
  Online online(example("harbour"));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("east", 5, 30, 95, 30, 0.0)}, 0.0);
  ASSERT_EQ(first.status, Status::solved) << first.tasks[0].message;
  const schedule::ScheduleEvent* handoff = nullptr;
  for (const auto& e : first.schedule.events)
    if (e.kind == EventKind::handoff && !handoff) handoff = &e;
  ASSERT_NE(handoff, nullptr);
  // Begun (the truck is on its way) when the dock closes for 30 s around its hand-off.
  const double at = handoff->time;
  session.advance(1.0);
  ASSERT_TRUE(session.committed(0));
  const planner::PlanResult& after = session.close(handoff->placement, at - 5.0, at + 25.0);
  ASSERT_EQ(after.tasks[0].status, Status::solved);
  double moved = -1.0;
  for (const auto& e : after.schedule.events)
    if (e.kind == EventKind::handoff && e.placement == handoff->placement) moved = e.time;
  EXPECT_GE(moved, at + 25.0);
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, ARobotUpAgainTakesTasks) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  session.robot_down(0, 1.0, std::nullopt);
  const planner::PlanResult& down = session.add({task("crate", 14, 30, 50, 50, 2.0)}, 2.0);
  ASSERT_EQ(down.tasks[0].status, Status::solved);
  EXPECT_EQ(robot_of(down, 0), 1);
  session.robot_up(0, 3.0);
  EXPECT_FALSE(session.unavailable()[0]);
  EXPECT_FALSE(session.down()[0]);
  const planner::PlanResult& up = session.add({task("drum", 12, 28, 30, 45, 4.0)}, 4.0);
  ASSERT_EQ(up.tasks[1].status, Status::solved) << up.tasks[1].message;
  EXPECT_EQ(robot_of(up, 1), 0);  // west is nearest again
  session.finish();
  expect_checked(online, session.history());
}

TEST(SessionFaults, WhatTheSessionIsToldIsInPlanJsonInTheOrderTold) {
  Online online(example("harbour"));
  planner::Session& session = *online.session;
  const auto index = [&](const char* name) { return online.loaded.scenario.robot_index(name); };
  const planner::PlanResult& first = session.add({task("east", 2, 2, 82, 2, 0.0)}, 0.0);
  EXPECT_FALSE(online.json(first).contains("faults"));  // nothing told: as before
  const geometry::Pose2 at = first.schedule.robots[index("truck1")].at(5.0);
  session.report(index("truck1"), 15.0, at);  // where it was to be at 5 s
  session.robot_down(index("truck2"), 20.0, 50.0);
  session.close(1, 30.0, 60.0);
  session.robot_down(index("boat1"), 25.0, std::nullopt);
  session.robot_up(index("truck2"), 40.0);
  const nlohmann::json faults = online.json(session.plan())["faults"];
  ASSERT_EQ(faults.size(), 4u) << faults.dump();
  EXPECT_EQ(faults[0]["kind"], "delay");
  EXPECT_EQ(faults[0]["robot"], "truck1");
  EXPECT_NEAR(faults[0]["start"].get<double>(), 5.0, 0.05);
  EXPECT_EQ(faults[0]["end"], 15.0);
  EXPECT_EQ(faults[0]["at"][0], at.x);
  EXPECT_EQ(faults[1]["kind"], "breakdown");
  EXPECT_EQ(faults[1]["robot"], "truck2");
  EXPECT_EQ(faults[1]["end"], 40.0);  // up again before its 50 s
  EXPECT_EQ(faults[2]["kind"], "closure");
  EXPECT_EQ(faults[2]["placement"], 1);
  EXPECT_FALSE(faults[2].contains("robot"));
  EXPECT_EQ(faults[2]["start"], 30.0);
  EXPECT_EQ(faults[2]["end"], 60.0);
  EXPECT_EQ(faults[3]["robot"], "boat1");
  EXPECT_TRUE(faults[3]["end"].is_null());  // for good
  session.finish();
  EXPECT_EQ(online.json(session.history())["faults"], faults);
  expect_checked(online, session.history());
}

// A long stream with faults told through it, as a working day is: the
// faults are executed on the live part of the schedule (what the session
// archived has happened), and the history still checks with every payload
// delivered.
TEST(SessionFaults, FaultsThroughALongStreamAreExecutedOnItsLivePartAndTheHistoryChecks) {
  Online online(yard(kTwoCarts + "  - {name: north, type: cart, start: [50, 55, 0]}\n"));
  planner::Session& session = *online.session;
  const int n = 60;
  int told = 0, reused_after_moving_out = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t moved = session.points_moved_out();
    const double now = 25.0 * i;
    const double sx = 36 + (i * 37) % 59, sy = 25 + (i * 13) % 30, gx = 5 + (i * 7) % 23, gy = 5 + (i * 11) % 50;
    session.add({task("t" + std::to_string(i), sx, sy, gx, gy, now)}, now);
    const int robot = i % 3;
    const double t = now + 3.0;
    if (i % 12 == 5) {
      session.robot_down(robot, t, t + 20.0);
    } else {
      // Where it was to be 20 s ago: 20 s late, unless it stood there anyway.
      // (The clock moving to t may archive the past up to t: the report is
      // executed from 20 s before, which must stay.)
      session.report(robot, t, session.plan().schedule.robots[robot].at(t - 20.0));
    }
    ++told;
    // The fault's execution graph, and what it took from the last one's:
    // a robot whose past was moved out since is found again as it was.
    const planner::Replanning& r = session.replannings().back();
    EXPECT_LE(r.execution_s, r.seconds);
    if (session.points_moved_out() > moved && r.graph_reused > 0) ++reused_after_moving_out;
  }
  EXPECT_EQ(told, n);
  EXPECT_GT(reused_after_moving_out, 0);
  EXPECT_GT(session.points_moved_out(), 0u);
  session.finish();
  const planner::PlanResult h = session.history();
  EXPECT_EQ(h.status, planner::Status::solved);
  for (int t = 0; t < n; ++t) EXPECT_GE(event_time(h, t, EventKind::dropoff), 0.0) << t;
  expect_checked(online, h);
}

TEST(SessionFaults, BadReportsChangeNothing) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  const std::string before = online.json(session.plan()).dump();
  const double clock = session.clock();
  EXPECT_THROW(session.robot_down(7, 1.0, std::nullopt), UsageError);
  EXPECT_THROW(session.robot_down(-1, 1.0, std::nullopt), UsageError);
  EXPECT_THROW(session.robot_down(0, 5.0, 4.0), UsageError);
  EXPECT_THROW(session.robot_up(1, 5.0), UsageError);  // not down
  EXPECT_THROW(session.close(9, 0.0, 10.0), UsageError);
  EXPECT_THROW(session.close(0, 10.0, 5.0), UsageError);
  EXPECT_THROW(session.report(0, 5.0, {3.0, 55.0, 0.0}), UsageError);  // nowhere near its way
  EXPECT_THROW(session.report(0, std::nan(""), {10.0, 30.0, 0.0}), UsageError);
  EXPECT_EQ(session.clock(), clock);
  EXPECT_EQ(online.json(session.plan()).dump(), before);
  EXPECT_TRUE(session.replannings().size() == 1u);
}

RC_GTEST_PROP(SessionFaultsProperty, WhateverHappensTheAnswersCheckAndEveryOtherPayloadIsDelivered, ()) {
  // One built harbour (hand-offs at four docks); a session per case.
  static const Online shared = [] {
    Online online(example("harbour"));
    online.session.reset();
    return online;
  }();
  planner::Session session(*shared.planner);
  const int robots = static_cast<int>(shared.loaded.scenario.robots.size());
  const auto x = [](int lo, int hi) { return static_cast<double>(*rc::gen::inRange(lo, hi)); };
  double now = 0.0;
  int tasks = 0;
  const int steps = *rc::gen::inRange(2, 7);
  for (int i = 0; i < steps; ++i) {
    now += x(0, 25);
    // Land on either bank, clear of the obstacles.
    const bool east = *rc::gen::arbitrary<bool>();
    const double sx = east ? x(2, 18) : x(82, 98), gx = east ? x(82, 98) : x(2, 18);
    switch (*rc::gen::inRange(0, 5)) {
      case 0:
      case 1: {
        const double sy = x(2, 58), gy = x(2, 58);
        session.add({task("t" + std::to_string(tasks++), sx, sy, gx, gy, now)}, now);
        RC_LOG() << "t = " << now << ": task t" << tasks - 1 << " (" << sx << ", " << sy << ") to (" << gx << ", " << gy
                 << ")\n";
      } break;
      case 2: {
        const int r = *rc::gen::inRange(0, robots);
        if (session.down()[r]) break;
        const bool for_good = *rc::gen::inRange(0, 4) == 0;
        const std::optional<double> until = for_good ? std::optional<double>() : now + x(1, 60);
        session.robot_down(r, now, until);
        RC_LOG() << "t = " << now << ": robot " << r << " down until " << until.value_or(-1) << "\n";
        break;
      }
      case 3: {
        // Late by up to 20 s: where it was planned that much before.
        const int r = *rc::gen::inRange(0, robots);
        const double lag = std::min(now, x(0, 20));
        const geometry::Pose2 where = session.plan().schedule.robots[r].at(now - lag);
        try {
          session.report(r, now, where);
          RC_LOG() << "t = " << now << ": robot " << r << " late by " << lag << "\n";
        } catch (const UsageError&) {
          // From before what the session still holds: refused, nothing changed.
        }
        break;
      }
      default: {
        const int placement = *rc::gen::inRange(0, 4);
        const double from = now + x(0, 20), until = now + x(21, 80);
        session.close(placement, from, until);
        RC_LOG() << "t = " << now << ": placement " << placement << " closed " << from << " to " << until << "\n";
        break;
      }
    }
  }
  session.finish();
  const planner::PlanResult h = session.history();
  const CheckReport report = shared.check(h);
  RC_LOG() << report.str();
  RC_ASSERT(report.ok());
  // A payload not delivered is stranded on a robot down for good, or its
  // robots are held up for good by one.
  for (const auto& t : h.tasks) {
    if (t.status == Status::solved) continue;
    RC_ASSERT(t.status == Status::stranded || t.status == Status::unscheduled || t.status == Status::infeasible);
    if (t.status == Status::stranded) RC_ASSERT(std::isinf(*session.down()[t.stranded->robot]));
    if (t.status == Status::unscheduled)
      RC_ASSERT(std::any_of(session.down().begin(), session.down().end(),
                            [](const std::optional<double>& d) { return d && std::isinf(*d); }));
  }
}

}  // namespace
}  // namespace itplan::test
