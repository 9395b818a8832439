// Executing planned schedules by their execution graphs (policies keep and
// reorder): with no faults the plan itself; with random stops, breakdowns
// and closures a history the independent checker accepts, every robot where
// it was meant to end, no deadlock; a late giver's receiver waits; a payload
// on a robot down for good is stranded, named; a robot late for a crossing
// is passed by the one that waited for it.
#include "execution/Executing.hpp"

#include "support/FleetWorld.hpp"
#include "support/RandomWorlds.hpp"
#include "support/SolvedCases.hpp"

#include <itplan/io/ScenarioWriter.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace itplan::test {
namespace {

const Planned& harbour() {
  static const Planned p = plan_scenario(example("harbour"));
  return p;
}

const Planned& fleet() {
  static const Planned p = plan_scenario(io::scenario_yaml(
      bench::fleet_world({.robots = 52, .payloads = 10, .samples_per_island = 250, .layout_seed = 3})));
  return p;
}

const schedule::ScheduleEvent* first_handoff(const schedule::Schedule& schedule) {
  for (const auto& e : schedule.events)
    if (e.kind == schedule::EventKind::handoff) return &e;
  return nullptr;
}

void expect_ends_as_planned(const schedule::Schedule& planned, const schedule::Schedule& executed) {
  ASSERT_EQ(planned.robots.size(), executed.robots.size());
  for (std::size_t r = 0; r < planned.robots.size(); ++r)
    EXPECT_TRUE(planned.robots[r].end_pose() == executed.robots[r].end_pose()) << "robot " << r;
}

TEST(Executor, WithNoFaultsTheExecutedScheduleIsThePlannedOne) {
  for (const auto& [p, policy] :
       {std::pair{&harbour(), execution::Policy::keep}, std::pair{&fleet(), execution::Policy::keep},
        std::pair{&fleet(), execution::Policy::reorder}}) {
    ASSERT_EQ(p->result.status, planner::Status::solved);
    const auto g = graph_of(*p);
    const Executed e = execute_plan(*p, g, {}, 1, policy);
    EXPECT_EQ(e.run.summary.reorders, 0);
    const auto& a = p->result.schedule;
    const auto& b = e.run.executed;
    for (std::size_t r = 0; r < a.robots.size(); ++r) {
      ASSERT_EQ(a.robots[r].points().size(), b.robots[r].points().size()) << "robot " << r;
      for (std::size_t i = 0; i < a.robots[r].points().size(); ++i) {
        EXPECT_EQ(a.robots[r].points()[i].t, b.robots[r].points()[i].t);
        EXPECT_TRUE(a.robots[r].points()[i].pose == b.robots[r].points()[i].pose);
      }
    }
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_EQ(a.events[i].time, b.events[i].time);
    EXPECT_EQ(b.makespan, a.makespan);
    EXPECT_EQ(e.run.summary.waiting_s, 0.0);
    EXPECT_TRUE(e.check.ok()) << e.check.str();
  }
}

TEST(Executor, AFleetStoppedAtRandomStaysClearOfItselfAndDeliversEverything) {
  const Planned& p = fleet();
  const auto g = graph_of(p);
  long delays = 0, reorders = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    execution::Faults faults;
    faults.delays = execution::Delays{0.02, 1.0, 60.0};
    const auto policy = seed % 2 ? execution::Policy::keep : execution::Policy::reorder;
    const Executed e = execute_plan(p, g, faults, seed, policy);
    EXPECT_TRUE(e.check.ok()) << "seed " << seed << ": " << e.check.str();
    EXPECT_EQ(e.run.summary.deadlocked, 0);
    EXPECT_EQ(e.run.summary.delivered, e.run.summary.payloads);
    EXPECT_GE(e.run.executed.makespan, p.result.schedule.makespan);
    expect_ends_as_planned(p.result.schedule, e.run.executed);
    delays += e.run.summary.delays;
    // The same seed, the same execution.
    const auto again = execution::execute(p.result.schedule, g, faults, seed, policy);
    EXPECT_EQ(again.executed.makespan, e.run.executed.makespan);
    EXPECT_EQ(again.summary.delays, e.run.summary.delays);
    EXPECT_EQ(again.turned, e.run.turned);
    reorders += e.run.summary.reorders;
    if (policy == execution::Policy::keep) {
      EXPECT_EQ(e.run.summary.reorders, 0);
    }
  }
  EXPECT_GT(delays, 10);
  EXPECT_GT(reorders, 0);
}

TEST(Executor, AGiverLateForItsHandOffIsWaitedForAndTheHandOffStillHappens) {
  const Planned& p = harbour();
  const auto g = graph_of(p);
  const schedule::ScheduleEvent* handoff = first_handoff(p.result.schedule);
  ASSERT_NE(handoff, nullptr);
  execution::Faults faults;
  // The giver stands still for 25 s just before the hand-off was to begin.
  faults.breakdowns.push_back({handoff->robot, std::max(0.0, handoff->time - 2.0), 25.0});
  const Executed e = execute_plan(p, g, faults, 1);
  EXPECT_TRUE(e.check.ok()) << e.check.str();
  EXPECT_EQ(e.run.summary.delivered, e.run.summary.payloads);
  double executed_at = -1.0;
  for (const auto& x : e.run.executed.events)
    if (x.kind == schedule::EventKind::handoff && x.task == handoff->task && x.robot == handoff->robot)
      executed_at = x.time;
  EXPECT_GE(executed_at, handoff->time + 20.0);  // the receiver waited
  EXPECT_GT(e.run.summary.waiting_s, 20.0);
}

TEST(Executor, ARobotDownForGoodWithAPayloadStrandsItNamingTheRobotAndTheTime) {
  const Planned& p = harbour();
  const auto g = graph_of(p);
  const auto& first = p.result.schedule.events.front();  // a pickup
  ASSERT_EQ(first.kind, schedule::EventKind::pickup);
  execution::Faults faults;
  faults.breakdowns.push_back({first.robot, first.time + 1.0, std::nullopt});
  const Executed e = execute_plan(p, g, faults, 1);
  EXPECT_TRUE(e.check.ok()) << e.check.str();
  ASSERT_FALSE(e.run.undelivered.empty());
  const auto& u = e.run.undelivered.front();
  EXPECT_EQ(u.task, first.task);
  EXPECT_TRUE(u.stranded);
  EXPECT_EQ(u.robot, first.robot);
  EXPECT_EQ(u.since, first.time + 1.0);
  const auto& task = e.json["tasks"][first.task];
  EXPECT_EQ(task["status"], "stranded");
  EXPECT_EQ(task["stranded"]["robot"], p.loaded.scenario.robots[first.robot].name);
  EXPECT_NE(task["message"].get<std::string>().find(p.loaded.scenario.robots[first.robot].name), std::string::npos);
  EXPECT_EQ(e.json["status"], "stranded");
}

TEST(Executor, AClosedDockHoldsItsHandOffUntilItOpens) {
  const Planned& p = harbour();
  const auto g = graph_of(p);
  const schedule::ScheduleEvent* handoff = first_handoff(p.result.schedule);
  ASSERT_NE(handoff, nullptr);
  execution::Faults faults;
  faults.closures.push_back({handoff->placement, handoff->time - 5.0, handoff->time + 30.0});
  const Executed e = execute_plan(p, g, faults, 1);
  EXPECT_TRUE(e.check.ok()) << e.check.str();
  for (const auto& x : e.run.executed.events) {
    if (x.kind == schedule::EventKind::handoff && x.placement == handoff->placement) {
      EXPECT_TRUE(x.time >= handoff->time + 30.0 || x.time < handoff->time - 5.0) << x.time;
    }
  }
  ASSERT_EQ(e.run.faults.size(), 1u);
  EXPECT_EQ(e.run.faults[0].kind, execution::FaultKind::closure);
}

// The harbour with hand-offs that take no time.
const Planned& instant_harbour() {
  static const Planned p = plan_scenario(replaced(example("harbour"), "handoff_cost: 4.0", "handoff_cost: 0.0"));
  return p;
}

TEST(Executor, AnInstantHandOffHappensOnceBothAreThereAndNotWhileItsDockIsClosed) {
  const Planned& p = instant_harbour();
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto g = graph_of(p);
  const schedule::ScheduleEvent* handoff = first_handoff(p.result.schedule);
  ASSERT_NE(handoff, nullptr);
  ASSERT_EQ(handoff->duration, 0.0);
  auto executed_time = [&](const Executed& e) {
    for (const auto& x : e.run.executed.events)
      if (x.kind == schedule::EventKind::handoff && x.task == handoff->task && x.robot == handoff->robot) return x.time;
    return -1.0;
  };
  for (const auto policy : {execution::Policy::keep, execution::Policy::reorder}) {
    // The giver stops for 30 s right at the hand-off: the receiver takes the payload and goes.
    execution::Faults stop;
    stop.breakdowns.push_back({handoff->robot, handoff->time, 30.0});
    const Executed late = execute_plan(p, g, stop, 1, policy);
    EXPECT_TRUE(late.check.ok()) << late.check.str();
    EXPECT_EQ(executed_time(late), handoff->time);
    EXPECT_EQ(late.run.summary.delivered, late.run.summary.payloads);
    // Its dock closed from just before it until 40 s later: both wait there.
    execution::Faults closed;
    closed.closures.push_back({handoff->placement, handoff->time - 1.0, handoff->time + 40.0});
    const Executed held = execute_plan(p, g, closed, 1, policy);
    EXPECT_TRUE(held.check.ok()) << held.check.str();
    EXPECT_EQ(executed_time(held), handoff->time + 40.0);
    EXPECT_EQ(held.run.summary.delivered, held.run.summary.payloads);
  }
}

TEST(Executor, ReorderLetsTheRobotThatWaitedPassOneLateForTheCrossing) {
  const Planned& p = fleet();
  const auto g = graph_of(p);
  ASSERT_FALSE(g.crossings.empty());
  int passed = 0;
  for (std::size_t c = 0; c < g.crossings.size() && passed < 3; ++c) {
    const auto& x = g.crossings[c];
    // The robot meant to cross first breaks down for 90 s just before it gets there.
    execution::Faults faults;
    faults.breakdowns.push_back({x.first, std::max(0.0, g.robots[x.first][x.turn.step.step].start - 0.5), 90.0});
    const Executed keep = execute_plan(p, g, faults, 1, execution::Policy::keep);
    const Executed reorder = execute_plan(p, g, faults, 1, execution::Policy::reorder);
    EXPECT_TRUE(reorder.check.ok()) << "crossing " << c << ": " << reorder.check.str();
    EXPECT_EQ(reorder.run.summary.deadlocked, 0);
    EXPECT_EQ(reorder.run.summary.delivered, reorder.run.summary.payloads);
    EXPECT_EQ(reorder.run.summary.reorders, static_cast<long>(reorder.run.turned.size()));
    if (std::find(reorder.run.turned.begin(), reorder.run.turned.end(), static_cast<int>(c)) ==
        reorder.run.turned.end())
      continue;  // it did not wait for it, or could not pass it
    ++passed;
    // It left the crossing sooner, and the late robot entered it after it had left.
    const std::size_t leaves = static_cast<std::size_t>(x.turn.after.step);
    const std::size_t enters = static_cast<std::size_t>(x.turn.step.step);
    EXPECT_LT(reorder.run.steps[x.second][leaves].end, keep.run.steps[x.second][leaves].end) << "crossing " << c;
    EXPECT_GE(reorder.run.steps[x.first][enters].start, reorder.run.steps[x.second][leaves].end);
    EXPECT_LE(reorder.run.summary.executed_makespan, keep.run.summary.executed_makespan + 1e-9);
  }
  EXPECT_EQ(passed, 3);
}

TEST(Executor, ReorderLetsRobotsPassOneDownForGoodBeforeItsCrossing) {
  const Planned& p = fleet();
  const auto g = graph_of(p);
  int passed = 0;
  for (std::size_t c = 0; c < g.crossings.size() && passed == 0; ++c) {
    const auto& x = g.crossings[c];
    execution::Faults faults;
    faults.breakdowns.push_back(
        {x.first, std::max(0.0, g.robots[x.first][x.turn.step.step].start - 0.5), std::nullopt});
    const Executed keep = execute_plan(p, g, faults, 1, execution::Policy::keep);
    const Executed reorder = execute_plan(p, g, faults, 1, execution::Policy::reorder);
    EXPECT_TRUE(reorder.check.ok()) << "crossing " << c << ": " << reorder.check.str();
    EXPECT_EQ(reorder.run.summary.deadlocked, 0);
    const std::size_t leaves = static_cast<std::size_t>(x.turn.after.step);
    if (keep.run.steps[x.second][leaves].end >= 0.0) continue;    // it did not wait for the broken robot there
    if (reorder.run.steps[x.second][leaves].end < 0.0) continue;  // it could not pass it (a cycle, or begun)
    ++passed;
    EXPECT_GE(reorder.run.summary.delivered, keep.run.summary.delivered);
    EXPECT_NE(std::find(reorder.run.turned.begin(), reorder.run.turned.end(), static_cast<int>(c)),
              reorder.run.turned.end());
  }
  EXPECT_EQ(passed, 1);
}

// Random rivers and yards, random stops of 1 to 60 s, either policy: the
// checker accepts the executed history, every payload arrives, every robot
// ends where planned.
RC_SOLVED_PROP(ExecutorProperty, RandomStopsOnRandomWorldsKeepEveryHistoryClear) {
  const std::string yaml = *rc::gen::inRange(0, 2) == 0 ? random_river() : random_yard();
  const Planned p = plan_scenario(yaml);
  if (p.result.status != planner::Status::solved) return false;
  const auto g = graph_of(p);
  RC_ASSERT(g.stats.plan_conflicts == 0L);
  execution::Faults faults;
  faults.delays = execution::Delays{*rc::gen::element(0.01, 0.05, 0.2), 1.0, 60.0};
  const int robots = static_cast<int>(p.loaded.scenario.robots.size());
  if (*rc::gen::inRange(0, 2) == 0)
    faults.breakdowns.push_back({*rc::gen::inRange(0, robots), static_cast<double>(*rc::gen::inRange(0, 60)),
                                 static_cast<double>(*rc::gen::inRange(1, 90))});
  const auto policy = *rc::gen::element(execution::Policy::keep, execution::Policy::reorder);
  const Executed e = execute_plan(p, g, faults, *rc::gen::inRange<std::uint64_t>(1, 1000), policy);
  if (!e.check.ok())
    RC_FAIL(std::string("the checker refuses the executed history (") + execution::to_string(policy) +
            "):" + e.check.str());
  RC_ASSERT(e.run.summary.deadlocked == 0L);
  RC_ASSERT(e.run.summary.delivered == e.run.summary.payloads);
  for (std::size_t r = 0; r < p.result.schedule.robots.size(); ++r)
    RC_ASSERT(p.result.schedule.robots[r].end_pose() == e.run.executed.robots[r].end_pose());
  return true;
}

}  // namespace
}  // namespace itplan::test
