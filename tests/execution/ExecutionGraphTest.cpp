// The execution graph of planned schedules: steps that tile each trajectory,
// dependencies that the plan itself keeps (what is waited for ends no later
// than the wait), none at one time (the schedule is clear), hand-offs
// whose robots meet, and crossings whose order may be turned round.
#include "execution/Executing.hpp"

#include "support/FleetWorld.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/io/ScenarioWriter.hpp>

#include <gtest/gtest.h>

#include <set>

namespace itplan::test {
namespace {

void expect_well_formed(const schedule::Schedule& schedule, const execution::ExecutionGraph& g) {
  ASSERT_EQ(g.robots.size(), schedule.robots.size());
  for (std::size_t r = 0; r < g.robots.size(); ++r) {
    const auto& steps = g.robots[r];
    if (steps.empty()) continue;
    EXPECT_EQ(steps.front().start, 0.0);
    EXPECT_GE(steps.back().end, schedule.robots[r].end_time());
    for (std::size_t i = 0; i < steps.size(); ++i) {
      EXPECT_LT(steps[i].start, steps[i].end) << "robot " << r << " step " << i;
      if (i > 0) {
        EXPECT_EQ(steps[i].start, steps[i - 1].end);
      }
      // A standing step does not move; a moving one does.
      const auto a = schedule.robots[r].at(steps[i].start), b = schedule.robots[r].at(steps[i].end);
      if (steps[i].kind != execution::StepKind::move) {
        EXPECT_TRUE(a == b) << "robot " << r << " step " << i;
      }
    }
  }
  for (const auto& d : g.dependencies) {
    const auto& waiting = g.robots[d.step.robot][d.step.step];
    const auto& awaited = g.robots[d.after.robot][d.after.step];
    EXPECT_NE(d.step.robot, d.after.robot);
    EXPECT_LE(awaited.end, waiting.start) << "the plan breaks its own dependency";
  }
  EXPECT_EQ(g.stats.plan_conflicts, 0);
  // A crossing: the second robot's steps wait on the first's, by
  // dependencies of its own; turned, one of the first's waits on the second.
  std::vector<int> owner(g.dependencies.size(), -1);
  for (std::size_t c = 0; c < g.crossings.size(); ++c) {
    const auto& x = g.crossings[c];
    ASSERT_FALSE(x.keep.empty());
    EXPECT_EQ(x.turn.step.robot, x.first);
    EXPECT_EQ(x.turn.after.robot, x.second);
    for (const std::size_t i : x.keep) {
      const auto& d = g.dependencies.at(i);
      EXPECT_EQ(d.kind, execution::DependencyKind::space);
      EXPECT_EQ(d.step.robot, x.second);
      EXPECT_EQ(d.after.robot, x.first);
      EXPECT_EQ(owner[i], -1) << "two crossings share a dependency";
      owner[i] = static_cast<int>(c);
    }
  }
}

TEST(ExecutionGraph, AHarbourPlansStepsThatTileEveryTrajectoryAndDependenciesThePlanKeeps) {
  const Planned p = plan_scenario(example("harbour"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto g = graph_of(p);
  expect_well_formed(p.result.schedule, g);
  // Every hand-off: each robot's hand-off step waits for the other's arrival, and each leaves after the other.
  long handoffs = 0, meets = 0;
  for (const auto& e : p.result.schedule.events) {
    if (e.kind != schedule::EventKind::handoff) continue;
    ++handoffs;
    const int gi = g.step_starting_at(e.robot, e.time), ri = g.step_starting_at(e.to, e.time);
    ASSERT_GT(gi, 0);
    ASSERT_GT(ri, 0);
    EXPECT_EQ(g.robots[e.robot][gi].kind, execution::StepKind::handoff);
    for (const auto& d : g.dependencies)
      if (d.kind == execution::DependencyKind::handoff &&
          ((d.step == execution::StepRef{e.robot, gi} && d.after == execution::StepRef{e.to, ri - 1}) ||
           (d.step == execution::StepRef{e.to, ri} && d.after == execution::StepRef{e.robot, gi - 1})))
        ++meets;
  }
  EXPECT_GT(handoffs, 0);
  EXPECT_EQ(meets, 2 * handoffs);
}

void expect_same_graph(const execution::ExecutionGraph& a, const execution::ExecutionGraph& b) {
  EXPECT_EQ(a.dependencies, b.dependencies);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t r = 0; r < a.robots.size(); ++r) {
    ASSERT_EQ(a.robots[r].size(), b.robots[r].size()) << r;
    for (std::size_t i = 0; i < a.robots[r].size(); ++i) {
      EXPECT_EQ(a.robots[r][i].start, b.robots[r][i].start);
      EXPECT_EQ(a.robots[r][i].end, b.robots[r][i].end);
    }
  }
  ASSERT_EQ(a.crossings.size(), b.crossings.size());
  for (std::size_t c = 0; c < a.crossings.size(); ++c) {
    EXPECT_EQ(a.crossings[c].keep, b.crossings[c].keep);
    EXPECT_EQ(a.crossings[c].turn, b.crossings[c].turn);
  }
  EXPECT_EQ(a.stats.samples, b.stats.samples);
  EXPECT_EQ(a.stats.sample_pairs, b.stats.sample_pairs);
  EXPECT_EQ(a.stats.conflicts, b.stats.conflicts);
}

// A planned fleet of 52 robots on an archipelago.
Planned fleet_of_fifty() {
  return plan_scenario(io::scenario_yaml(
      bench::fleet_world({.robots = 52, .payloads = 10, .samples_per_island = 250, .layout_seed = 3})));
}

TEST(ExecutionGraph, AFleetOfFiftyHasSpaceDependenciesFoundWithoutComparingAllPairs) {
  const Planned p = fleet_of_fifty();
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto g = graph_of(p);
  expect_well_formed(p.result.schedule, g);
  long space = 0;
  for (const auto& d : g.dependencies) space += d.kind == execution::DependencyKind::space;
  EXPECT_GT(space, 0);
  EXPECT_FALSE(g.crossings.empty());
  // The hash compares samples that come near each other, not every sample with every other.
  EXPECT_LT(g.stats.sample_pairs, g.stats.samples * g.stats.samples / 50);
  // The same schedule, the same graph.
  expect_same_graph(graph_of(p), g);
}

TEST(ExecutionGraph, ACacheComparesOnlyTheRobotsThatChangedAndBuildsTheSameGraph) {
  const Planned p = fleet_of_fifty();
  const std::size_t robots = p.loaded.scenario.robots.size();
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto movers = movers_of_plan(p);
  const double h = p.result.stats.schedule_time_step;
  execution::ExecutionGraphCache cache;
  const auto first = execution::execution_graph(p.result.schedule, movers, h, &cache);
  EXPECT_EQ(cache.reused(), 0u);
  expect_same_graph(first, graph_of(p));
  // The same schedule again: every robot from the cache.
  expect_same_graph(execution::execution_graph(p.result.schedule, movers, h, &cache), first);
  EXPECT_EQ(cache.reused(), robots);
  // A robot down for 30 s a third of the way: it and those that wait for
  // it change, the others do not.
  int busiest = 0;
  for (std::size_t r = 0; r < first.robots.size(); ++r)
    if (first.robots[r].size() > first.robots[busiest].size()) busiest = static_cast<int>(r);
  execution::Faults faults;
  faults.breakdowns.push_back({busiest, p.result.schedule.makespan / 3.0, 30.0});
  const execution::Execution run = execution::execute(p.result.schedule, first, faults, 1);
  const auto cached = execution::execution_graph(run.executed, movers, h, &cache);
  EXPECT_GT(cache.reused(), 0u);
  EXPECT_LT(cache.reused(), robots);
  expect_same_graph(cached, execution::execution_graph(run.executed, movers, h));
  // And back: the robots that changed back are compared again.
  expect_same_graph(execution::execution_graph(p.result.schedule, movers, h, &cache), first);
}

TEST(ExecutionGraph, ACacheMendedFaultAfterFaultBuildsTheGraphBuiltAfresh) {
  const Planned p = fleet_of_fifty();
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto movers = movers_of_plan(p);
  const double h = p.result.stats.schedule_time_step;
  const int robots = static_cast<int>(p.loaded.scenario.robots.size());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    core::Rng rng(seed);
    execution::ExecutionGraphCache cache;
    schedule::Schedule schedule = p.result.schedule;
    auto graph = execution::execution_graph(schedule, movers, h, &cache);
    // Each fault executed on the schedule the last left: robots down for
    // a while at random times, later and later.
    for (int k = 1; k <= 4; ++k) {
      execution::Faults faults;
      for (int b = 0; b < 3; ++b)
        faults.breakdowns.push_back({static_cast<int>(rng.uniform01() * robots) % robots,
                                     schedule.makespan * (0.15 * k + 0.1 * rng.uniform01()),
                                     5.0 + 40.0 * rng.uniform01()});
      schedule = execution::execute(schedule, graph, faults, seed).executed;
      graph = execution::execution_graph(schedule, movers, h, &cache);
      SCOPED_TRACE("seed " + std::to_string(seed) + ", fault " + std::to_string(k));
      expect_same_graph(graph, execution::execution_graph(schedule, movers, h));
    }
  }
}

TEST(ExecutionGraph, ACacheKeepsWhatItFoundOfRobotsWhosePastWasMovedOut) {
  const Planned p = fleet_of_fifty();
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto movers = movers_of_plan(p);
  const double h = p.result.stats.schedule_time_step;
  execution::ExecutionGraphCache cache;
  execution::execution_graph(p.result.schedule, movers, h, &cache);
  // As a session moves out what has happened: each robot's points before
  // the horizon but the last two.
  const double horizon = p.result.schedule.makespan / 3.0;
  schedule::Schedule live = p.result.schedule;
  std::size_t cut = 0;
  for (auto& trajectory : live.robots) {
    const auto& q = trajectory.points();
    const auto before = static_cast<std::size_t>(
        std::count_if(q.begin(), q.end(), [&](const schedule::TimedPose& x) { return x.t <= horizon; }));
    if (before > 2) trajectory.drop_front(before - 2), ++cut;
  }
  ASSERT_GT(cut, live.robots.size() / 3);
  double from = 0.0;
  for (const auto& trajectory : live.robots) from = std::max(from, trajectory.points().front().t);
  const auto kept = execution::execution_graph(live, movers, h, &cache);
  const auto fresh = execution::execution_graph(live, movers, h);
  // Every robot's pairs from the cache, its samples those of now.
  EXPECT_EQ(cache.reused(), live.robots.size());
  EXPECT_EQ(kept.stats.samples, fresh.stats.samples);
  // Not the fresh graph (its staircases begin at the fronts), but as safe:
  // robots that others wait for after the horizon, down just before they
  // pass, and every other robot executed by the graph collides with no one
  // (checked: the past as it was, then the execution from the fronts on).
  // Dropping the kept pairs' meetings makes boats collide.
  execution::Faults faults;
  std::set<int> awaited;
  for (const auto& d : fresh.dependencies) {
    const auto& step = fresh.robots[d.after.robot][d.after.step];
    if (d.kind == execution::DependencyKind::space && step.end - 1.0 > from && awaited.size() < 12 &&
        awaited.insert(d.after.robot).second)
      faults.breakdowns.push_back({d.after.robot, step.end - 1.0, 30.0});
  }
  ASSERT_GE(awaited.size(), 4u);
  for (const auto* graph : {&kept, &fresh}) {
    execution::Execution run = execution::execute(live, *graph, faults, 1, execution::Policy::keep);
    EXPECT_GT(run.summary.waiting_s, 0.0);
    EXPECT_EQ(run.summary.delivered, run.summary.payloads);
    for (std::size_t r = 0; r < live.robots.size(); ++r) {
      const double front = live.robots[r].points().front().t;
      std::vector<schedule::TimedPose> points = p.result.schedule.robots[r].until(front).points();
      for (const auto& q : run.executed.robots[r].points())
        if (q.t > front) points.push_back(q);
      run.executed.robots[r] = schedule::Trajectory::of_points(std::move(points));
    }
    const CheckReport check =
        check_plan(p.loaded.scenario, p.loaded.free_spaces,
                   nlohmann::json::parse(io::executed_plan_json(p.text, p.loaded.scenario, *graph, run)));
    EXPECT_TRUE(check.ok()) << (graph == &kept ? "kept" : "fresh") << check.str();
  }
}

}  // namespace
}  // namespace itplan::test
