// The online session: tasks added while the fleet works, the past kept,
// tasks not yet begun replanned, the history accepted by the checker.
#include "Online.hpp"

#include <itplan/Error.hpp>
#include <itplan/planner/Session.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

namespace itplan::test {
namespace {

// Whether two schedules put robot r at the same pose at every time up to `until`.
bool same_until(const schedule::Schedule& a, const schedule::Schedule& b, std::size_t r, double until) {
  for (double t = 0.0; t <= until; t += 0.25) {
    const geometry::Pose2 p = a.robots[r].at(t), q = b.robots[r].at(t);
    if (std::hypot(p.x - q.x, p.y - q.y) > 1e-9 || std::abs(p.theta - q.theta) > 1e-9) return false;
  }
  return true;
}

bool same_until(const schedule::Schedule& a, const schedule::Schedule& b, double until) {
  for (std::size_t r = 0; r < a.robots.size(); ++r)
    if (!same_until(a, b, r, until)) return false;
  return true;
}

// When the robot's motion under way at `t` ends (t itself when it stands then).
double motion_end(const schedule::Trajectory& trajectory, double t) {
  const auto& p = trajectory.points();
  const auto moves = [&](std::size_t j) { return !(p[j].pose == p[j - 1].pose); };
  std::size_t j = 1;
  while (j < p.size() && !(p[j - 1].t < t && t < p[j].t)) ++j;
  if (j == p.size() || !moves(j)) return t;
  while (j + 1 < p.size() && moves(j + 1)) ++j;
  return p[j].t;
}

TEST(Session, EveryMotionIsCheckedWhenItStarts) {
  // The first arrivals' flow searches would otherwise check them, each
  // searching the roadmap again for every invalid one it meets.
  const auto loaded = io::load_scenario_text(yard(kTwoCarts), "online.yaml");
  planner::Planner planner(loaded.scenario, loaded.free_spaces, 7);
  planner.build();
  const auto count = [&](graph::Verdict verdict) {
    std::size_t n = 0;
    for (graph::VertexId v = 0; v < planner.roadmap().num_vertices(); ++v)
      for (const auto [u, e, w] : planner.roadmap().out_edges(v))
        if (planner.roadmap().usable(e, true) && planner.roadmap().verdict(e) == verdict) ++n;
    return n;
  };
  const std::size_t lazy = count(graph::Verdict::unchecked);
  ASSERT_GT(lazy, 100u);  // built lazily
  planner::Session session(planner);
  EXPECT_EQ(count(graph::Verdict::unchecked), 0u);
  // Each motion appears in both its ends' lists.
  EXPECT_GE(session.plan().stats.edge_checks, static_cast<long>(lazy / 2));
  const auto& plan = session.add({task("across", 20, 15, 45, 15, 0)}, 0.0);
  ASSERT_EQ(plan.tasks[0].status, planner::Status::solved) << plan.tasks[0].message;
}

TEST(Session, APayloadReleasedAt100IsNotPickedUpBefore) {
  Online online(yard(kTwoCarts));
  const auto& plan = online.session->add({task("late", 12, 30, 50, 50, 100.0)}, 0.0);
  ASSERT_EQ(plan.tasks[0].status, planner::Status::solved) << plan.tasks[0].message;
  EXPECT_GE(event_time(plan, 0, schedule::EventKind::pickup), 100.0);
  online.session->finish();
  EXPECT_TRUE(online.check(online.session->history()).ok()) << online.check(online.session->history()).str();
}

TEST(Session, APayloadAddedWhileRobotsMoveIsDeliveredAndThePastIsKept) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  const planner::PlanResult first = session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  ASSERT_EQ(first.status, planner::Status::solved) << first.tasks[0].message;
  // At 12 s the crate's robot is on its way; a drum arrives.
  const int carrier = robot_of(first, 0);
  const double now = 12.0;
  ASSERT_GT(motion_end(first.schedule.robots[carrier], now), now) << "the carrier should be moving at 12 s";
  const planner::PlanResult second = session.add({task("drum", 60, 10, 20, 50, now)}, now);
  ASSERT_EQ(second.status, planner::Status::solved) << second.tasks[1].message;
  EXPECT_TRUE(session.committed(0));
  EXPECT_GE(event_time(second, 1, schedule::EventKind::pickup), now);
  // The past stands, and the motion under way at 12 s is finished as it was planned.
  for (std::size_t r = 0; r < first.schedule.robots.size(); ++r)
    EXPECT_TRUE(same_until(first.schedule, second.schedule, r, motion_end(first.schedule.robots[r], now))) << r;
  session.finish();
  const planner::PlanResult history = session.history();
  ASSERT_EQ(history.status, planner::Status::solved);
  EXPECT_GT(event_time(history, 1, schedule::EventKind::dropoff), now);
  const CheckReport report = online.check(history);
  EXPECT_TRUE(report.ok()) << report.str();
  // plan.json says when each payload arrived and how long it took from its release.
  const nlohmann::json j = online.json(history);
  EXPECT_NEAR(j["tasks"][1]["service_time"].get<double>(), j["tasks"][1]["delivered"].get<double>() - now, 1e-9);
  EXPECT_EQ(j["tasks"][1]["release"], now);
}

TEST(Session, ReplanningRevisesAnAssignmentNotYetBegun) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  // West carries a crate east to the middle; a parcel there, released at 60 s,
  // waits for it: west is nearest then.
  const planner::PlanResult first =
      session.add({task("crate", 12, 30, 50, 30, 0.0), task("parcel", 52, 32, 56, 52, 60.0)}, 0.0);
  ASSERT_EQ(first.status, planner::Status::solved);
  ASSERT_EQ(online.loaded.scenario.robots[robot_of(first, 0)].name, "west");
  ASSERT_EQ(online.loaded.scenario.robots[robot_of(first, 1)].name, "west");
  // At 10 s a sack arrives where west will be: west takes the sack, and
  // east, idle all along, the parcel (not begun, so revised).
  const planner::PlanResult second = session.add({task("sack", 50, 28, 12, 28, 10.0)}, 10.0);
  ASSERT_EQ(second.status, planner::Status::solved) << second.tasks[2].message;
  EXPECT_TRUE(session.committed(0));
  EXPECT_FALSE(session.committed(1));
  EXPECT_EQ(online.loaded.scenario.robots[robot_of(second, 2)].name, "west");
  EXPECT_EQ(online.loaded.scenario.robots[robot_of(second, 1)].name, "east");
  EXPECT_GE(event_time(second, 1, schedule::EventKind::pickup), 60.0);
  session.finish();
  const CheckReport report = online.check(session.history());
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(Session, PayloadsArrivingAcrossTheRiverAreHandedOverAndTheHistoryChecks) {
  Online online(example("river"));
  planner::Session& session = *online.session;
  session.add({task("east", 5, 30, 95, 30, 0.0)}, 0.0);
  // The boat is on its way to the first package when the second arrives.
  const planner::PlanResult& plan = session.add({task("west", 95, 20, 5, 20, 20.0)}, 20.0);
  ASSERT_EQ(plan.status, planner::Status::solved) << plan.tasks[1].message;
  EXPECT_EQ(plan.tasks[1].subtasks.size(), 3u);  // truck, boat, truck
  session.finish();
  const planner::PlanResult h = session.history();
  EXPECT_GE(event_time(h, 1, schedule::EventKind::pickup), 20.0);
  const CheckReport report = online.check(h);
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(Session, ALongBacklogIsReplannedOnlyInItsLatestPart) {
  Online online(yard(kTwoCarts + "  - {name: north, type: cart, start: [50, 55, 0]}\n"));
  planner::Session& session = *online.session;
  // Twelve payloads released late: none begun at 1 s, so all but the
  // latest eight scheduled keep their plans when a thirteenth arrives.
  std::vector<scenario::Task> backlog;
  for (int i = 0; i < 12; ++i)
    backlog.push_back(
        task("b" + std::to_string(i), 40 + 4 * i, 25 + (i % 3) * 10, 10 + 2 * i, 50 - (i % 4) * 10, 300.0 + 20 * i));
  const planner::PlanResult first = session.add(backlog, 0.0);
  ASSERT_EQ(first.status, planner::Status::solved);
  const planner::PlanResult second = session.add({task("late", 60, 10, 20, 40, 1.0)}, 1.0);
  ASSERT_EQ(second.status, planner::Status::solved) << second.tasks[12].message;
  int same = 0;
  for (int t = 0; t < 12; ++t)
    same += event_time(first, t, schedule::EventKind::dropoff) == event_time(second, t, schedule::EventKind::dropoff);
  EXPECT_GE(same, 4);  // the four scheduled first are kept as they were
  const planner::Replanning& last = session.replannings().back();
  EXPECT_EQ(last.replanned, 9);  // the latest eight and the new one
  // Its parts, each measured within it: nine tasks searched and scheduled.
  EXPECT_GT(last.search_s, 0.0);
  EXPECT_GT(last.schedule_s, 0.0);
  EXPECT_LE(last.search_s + last.auction_s + last.schedule_s, last.seconds);
  EXPECT_GE(last.schedule_expansions, 9);
  EXPECT_EQ(second.stats.schedule.reorders,
            session.replannings().front().reorders + last.reorders);  // the session's own, summed
  session.finish();
  const planner::PlanResult h = session.history();
  for (int t = 0; t < 13; ++t) EXPECT_GE(event_time(h, t, schedule::EventKind::dropoff), 0.0) << t;
  const CheckReport report = online.check(h);
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(Session, HistoryBeforeTheEndHoldsWhatIsCommitted) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  session.add({task("crate", 14, 30, 80, 50, 0.0), task("later", 88, 20, 60, 10, 200.0)}, 0.0);
  session.advance(5.0);
  EXPECT_TRUE(session.committed(0));
  EXPECT_FALSE(session.committed(1));
  const planner::PlanResult h = session.history();
  EXPECT_EQ(h.tasks[0].status, planner::Status::solved);
  EXPECT_EQ(h.tasks[1].status, planner::Status::pending);
  EXPECT_EQ(online.json(h)["tasks"][1]["status"], "pending");
  EXPECT_NE(h.tasks[1].message.find("not begun"), std::string::npos);
  EXPECT_LT(event_time(h, 1, schedule::EventKind::pickup), 0.0);
  const CheckReport report = online.check(h);
  EXPECT_TRUE(report.ok()) << report.str();
  // The clock never goes back, nor beyond its bound: refused, changing nothing.
  EXPECT_THROW(session.advance(1.0), UsageError);
  EXPECT_THROW(session.advance(std::nan("")), UsageError);
  EXPECT_THROW(session.advance(1e300), UsageError);
  EXPECT_THROW(session.add({task("back", 14, 30, 80, 50, 1.0)}, 1.0), UsageError);
  EXPECT_EQ(session.clock(), 5.0);
  EXPECT_EQ(session.plan().queried.size(), 2u);
}

TEST(Session, BadTasksChangeNothing) {
  Online online(yard(kTwoCarts));
  planner::Session& session = *online.session;
  session.add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  const std::string before = online.json(session.plan()).dump();
  try {
    session.add({task("crate", 20, 20, 40, 40, 5.0)}, 5.0);
    FAIL() << "a second crate was accepted";
  } catch (const scenario::InvalidScenario& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].path, "tasks[0].name");
  }
  EXPECT_THROW(session.add({task("far", 500, 20, 40, 40, 5.0)}, 5.0), scenario::InvalidScenario);
  EXPECT_EQ(online.json(session.plan()).dump(), before);
  EXPECT_EQ(session.clock(), 0.0);
  EXPECT_EQ(session.replannings().size(), 1u);
}

TEST(Session, ThePlannerAnswersNoOtherQueryWhileASessionIsOpen) {
  // A batch query or forget() would rewind the roadmap to as built, under
  // the task nodes the session's schedule stands on.
  Online online(yard(kTwoCarts));
  planner::Planner& planner = *online.planner;
  const std::size_t as_built = planner.roadmap().num_vertices();
  online.session->add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  const std::size_t with_task = planner.roadmap().num_vertices();
  ASSERT_GT(with_task, as_built);
  EXPECT_THROW(planner.plan({.tasks = {task("drum", 20, 20, 40, 40, 0.0)}}), UsageError);
  EXPECT_THROW(planner.forget(), UsageError);
  EXPECT_THROW(planner::Session second(planner), UsageError);
  EXPECT_EQ(planner.roadmap().num_vertices(), with_task);
  online.session->add({task("drum", 20, 20, 40, 40, 3.0)}, 3.0);
  online.session->finish();
  EXPECT_TRUE(online.check(online.session->history()).ok()) << online.check(online.session->history()).str();
  // Closed, the session takes its task nodes with it and the planner plans again.
  online.session.reset();
  EXPECT_EQ(planner.roadmap().num_vertices(), as_built);
  EXPECT_EQ(planner.plan({.tasks = {task("drum", 20, 20, 40, 40, 0.0)}}).status, planner::Status::solved);
}

TEST(Session, ASessionSurvivesAMoveOfItsPlanner) {
  Online online(yard(kTwoCarts));
  online.session->add({task("crate", 14, 30, 80, 50, 0.0)}, 0.0);
  planner::Planner moved(std::move(*online.planner));
  online.session->add({task("drum", 20, 20, 40, 40, 3.0)}, 3.0);
  online.session->finish();
  const planner::PlanResult history = online.session->history();
  EXPECT_EQ(history.status, planner::Status::solved);
  EXPECT_TRUE(online.check(history).ok()) << online.check(history).str();
  EXPECT_THROW(moved.plan(), UsageError);  // still the session's
  online.session.reset();
  EXPECT_FALSE(online.planner->built());
  EXPECT_THROW(online.planner->plan(), UsageError);
}

TEST(Session, TheResultsStatusFollowsOneRuleForBatchAndSession) {
  const auto status = [](std::vector<planner::Status> of) {
    std::vector<planner::TaskPlan> plans;
    for (const auto s : of) {
      planner::TaskPlan plan;
      plan.status = s;
      plans.push_back(plan);
    }
    return planner::overall_status(plans);
  };
  using enum planner::Status;
  EXPECT_EQ(status({}), solved);
  EXPECT_EQ(status({solved, pending}), pending);
  EXPECT_EQ(status({pending, unscheduled}), unscheduled);
  EXPECT_EQ(status({unscheduled, infeasible}), infeasible);
  // The query did not finish: more time may plan the rest, whatever one task proved.
  EXPECT_EQ(status({infeasible, timeout}), timeout);
  EXPECT_EQ(status({cancelled, infeasible}), cancelled);
}

// A long stream, as a working day is: the session forgets what can no
// longer matter (the reservations before its clock, the task nodes of
// committed tasks once no robot stands at them) and keeps its past apart
// from the scheduler, and what it plans is no worse for it: every payload
// delivered, the history checked.
TEST(Session, ALongStreamForgetsItsPastAndTheHistoryChecks) {
  Online online(yard(kTwoCarts + "  - {name: north, type: cart, start: [50, 55, 0]}\n"));
  planner::Session& session = *online.session;
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    const double now = 25.0 * i;
    // Points clear of the obstacle (x 30..34, y 10..20), spread over the yard.
    const double sx = 36 + (i * 37) % 59, sy = 25 + (i * 13) % 30, gx = 5 + (i * 7) % 23, gy = 5 + (i * 11) % 50;
    session.add({task("t" + std::to_string(i), sx, sy, gx, gy, now)}, now);
  }
  // Most committed tasks' nodes are out of the searches by now.
  const graph::Roadmap& roadmap = online.planner->roadmap();
  long nodes = 0, detached = 0;
  for (int t = 0; t < n; ++t) {
    if (!session.committed(t)) continue;
    const search::TaskNodes& task_nodes = online.planner->task_nodes().at(t);
    for (graph::VertexId v = task_nodes.start; v < task_nodes.end; ++v) {
      ++nodes;
      detached += roadmap.detached(v);
    }
  }
  EXPECT_GT(nodes, 0);
  EXPECT_GE(2 * detached, nodes) << detached << " of " << nodes;
  // And the trajectories' past is out of the scheduler, put back in the history.
  EXPECT_GT(session.points_moved_out(), 0u);
  session.finish();
  const planner::PlanResult h = session.history();
  EXPECT_EQ(h.status, planner::Status::solved);
  for (int t = 0; t < n; ++t) EXPECT_GE(event_time(h, t, schedule::EventKind::dropoff), 0.0) << t;
  const CheckReport report = online.check(h);
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(Session, TheSameArrivalsGiveTheSameHistory) {
  const auto run = [] {
    Online online(yard(kTwoCarts + "  - {name: north, type: cart, start: [50, 55, 0]}\n"));
    online.session->add({task("a", 14, 30, 80, 50, 0.0), task("b", 70, 10, 20, 45, 0.0)}, 0.0);
    online.session->add({task("c", 40, 40, 85, 15, 7.0)}, 7.0);
    online.session->add({task("d", 88, 50, 12, 12, 21.0)}, 21.0);
    online.session->finish();
    nlohmann::json j = online.json(online.session->history());
    j.erase("stats");
    return j.dump();
  };
  EXPECT_EQ(run(), run());
}

// Random streams: every replanning keeps the past (poses up to the clock)
// and the finished history passes the checker with every payload delivered.
RC_GTEST_PROP(SessionProperty, ReplanningKeepsThePastAndTheHistoryChecks, ()) {
  // One built planner; a session per case, one at a time.
  static const Online shared = [] {
    Online online(yard(kTwoCarts + "  - {name: north, type: cart, start: [50, 55, 0]}\n"));
    online.session.reset();
    return online;
  }();
  planner::Session session(*shared.planner);
  const int n = *rc::gen::inRange(1, 5);
  double now = 0.0;
  planner::PlanResult previous = session.plan();
  for (int i = 0; i < n; ++i) {
    now += *rc::gen::inRange(0, 30);
    const auto x = [](int lo, int hi) { return static_cast<double>(*rc::gen::inRange(lo, hi)); };
    // Points clear of the obstacle (x 30..34, y 10..20).
    const double sx = x(36, 95), sy = x(25, 55), gx = x(5, 28), gy = x(5, 55);
    const planner::PlanResult& plan = session.add({task("t" + std::to_string(i), sx, sy, gx, gy, now)}, now);
    RC_ASSERT(same_until(previous.schedule, plan.schedule, now));
    previous = plan;
  }
  session.finish();
  const planner::PlanResult h = session.history();
  RC_ASSERT(h.status == planner::Status::solved);
  for (int i = 0; i < n; ++i) RC_ASSERT(event_time(h, i, schedule::EventKind::pickup) >= h.queried[i].release - 1e-9);
  const CheckReport report = shared.check(h);
  RC_ASSERT(report.ok());
}

}  // namespace
}  // namespace itplan::test
