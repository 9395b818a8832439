// The coordinator's policy (planner/Coordinator.hpp) against a schedule
// scripted to fail: the query's order first, priority to a blocked task over
// the earlier one that moved the robot in its way (each pair once), robots
// excluded one after another where no order helps, a stop that leaves
// the rest unplanned, and regret insertion. Whole scenarios through the planner: CoordinatorTest.cpp.
#include <itplan/planner/Coordinator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace itplan::test {
namespace {

using planner::Coordinator;
using planner::Status;
using planner::TaskPlan;

// Tasks are scheduled in a list; task t moves the robots of moves[t], and
// fails while a task in blocked_by[t] is scheduled, blocked by what it moved;
// a subtask's robot in failing_robots fails its leg.
class ScriptedSchedule final : public planner::CoordinatedSchedule {
 public:
  std::map<int, std::set<int>> moves, blocked_by;
  std::set<int> failing_robots;
  std::vector<int> scheduled;
  std::vector<std::vector<int>> checkpoints{{}};
  int added = 0;

  graph::VertexId parked_at(int robot) const override { return static_cast<graph::VertexId>(100 + robot); }
  // 10 s of the robot's time per task it has done.
  double free_at(int robot) const override {
    double t = 0.0;
    for (const int task : scheduled)
      if (robot_of.at(task) == robot) t += 10.0;
    return t;
  }
  long legs() const override { return added; }
  std::optional<schedule::ScheduleFailure> add_task(int task, const std::vector<search::Subtask>& subtasks,
                                                    const core::StopCondition&) override {
    for (const int other : blocked_by[task])
      if (std::count(scheduled.begin(), scheduled.end(), other))
        return schedule::ScheduleFailure{"blocked", {*moves[other].begin()}, -1};
    for (const auto& s : subtasks)
      if (failing_robots.count(s.robot))
        return schedule::ScheduleFailure{"robot " + std::to_string(s.robot), {}, s.robot};
    scheduled.push_back(task);
    robot_of[task] = subtasks.front().robot;
    ++added;
    return std::nullopt;
  }
  // Each task takes 10 s of its robot's time, in the order scheduled.
  double dropoff_of(int task) const override {
    double t = 0.0;
    for (const int other : scheduled) {
      if (robot_of.at(other) == robot_of.at(task)) t += 10.0;
      if (other == task) return t;
    }
    return -1.0;
  }
  void stash(int k) override { stashed = {k, checkpoints, scheduled, robot_of}; }
  void unstash() override {
    checkpoints = stashed.checkpoints;
    scheduled = stashed.scheduled;
    robot_of = stashed.robot_of;
  }
  std::map<int, int> robot_of;
  struct {
    int from = 0;
    std::vector<std::vector<int>> checkpoints;
    std::vector<int> scheduled;
    std::map<int, int> robot_of;
  } stashed;
  void checkpoint() override { checkpoints.push_back(scheduled); }
  void rewind(int k) override {
    checkpoints.resize(k + 1);
    scheduled = checkpoints[k];
  }
  bool moved_after(int k, int robot) const override {
    for (const int t : checkpoints[k + 1])
      if (!std::count(checkpoints[k].begin(), checkpoints[k].end(), t) && moves.count(t) && moves.at(t).count(robot))
        return true;
    return false;
  }
};

// A solved plan whose one subtask takes the first robot not excluded.
struct Planning {
  std::vector<int> calls;
  std::vector<std::vector<char>> exclusions;
  int stop_at = -1;  // the call that finds time ran out
  TaskPlan operator()(int task, search::Fleet& fleet) {
    if (static_cast<int>(calls.size()) == stop_at) throw core::Stopped(core::StopReason::time_limit);
    calls.push_back(task);
    exclusions.push_back(fleet.excluded);
    TaskPlan plan;
    plan.task = task;
    plan.status = Status::solved;
    search::Subtask s;
    for (int r = 0; r < static_cast<int>(fleet.excluded.size()); ++r)
      if (!fleet.excluded[r]) {
        s.robot = r;
        break;
      }
    plan.subtasks.push_back(s);
    return plan;
  }
};

planner::CoordinatorOptions improving(long iterations) {
  planner::CoordinatorOptions options;
  options.improvement_iterations = iterations;
  return options;
}

std::vector<TaskPlan> run(Coordinator& coordinator, Planning& planning) {
  search::Fleet fleet;
  return coordinator.run(std::ref(planning), fleet, {});
}

TEST(CoordinatorPolicy, WithoutConflictsTheQuerysOrderStandsAndEachTaskIsPlannedOnce) {
  ScriptedSchedule schedule;
  Coordinator coordinator({"a", "b", "c"}, 3, schedule);
  Planning planning;
  const auto plans = run(coordinator, planning);
  ASSERT_EQ(plans.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(plans[i].status, Status::solved);
  EXPECT_EQ(coordinator.order(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(planning.calls, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(coordinator.reorders(), 0);
  EXPECT_EQ(schedule.scheduled, (std::vector<int>{0, 1, 2}));
  // Where each robot is parked reaches the planning step.
  search::Fleet given, seen;
  Coordinator again({"a"}, 2, schedule);
  again.run(
      [&](int, search::Fleet& f) {
        seen = f;
        return TaskPlan{};
      },
      given, {});
  EXPECT_EQ(seen.at, (std::vector<graph::VertexId>{100, 101}));
}

TEST(CoordinatorPolicy, ABlockedTaskGoesBeforeTheTaskThatMovedTheRobotInItsWay) {
  ScriptedSchedule schedule;
  schedule.moves = {{0, {5}}, {1, {6}}, {2, {7}}};
  schedule.blocked_by[2] = {1};  // task 1 parks robot 6 where task 2 must pass
  Coordinator coordinator({"a", "b", "c"}, 8, schedule);
  Planning planning;
  const auto plans = run(coordinator, planning);
  for (const auto& p : plans) EXPECT_EQ(p.status, Status::solved) << p.message;
  EXPECT_EQ(coordinator.order(), (std::vector<int>{0, 2, 1}));
  EXPECT_TRUE(coordinator.gave_priority(2, 1));
  EXPECT_FALSE(coordinator.gave_priority(2, 0));
  EXPECT_EQ(coordinator.reorders(), 1);
  // Rewound to before task 1, the tasks before it kept: 0, 1, 2 (fails), then 2, 1.
  EXPECT_EQ(planning.calls, (std::vector<int>{0, 1, 2, 2, 1}));
  EXPECT_EQ(schedule.scheduled, (std::vector<int>{0, 2, 1}));
}

TEST(CoordinatorPolicy, EachPairIsReorderedOnceSoMutualBlockersEnd) {
  ScriptedSchedule schedule;
  schedule.moves = {{0, {0}}, {1, {1}}};
  schedule.blocked_by = {{0, {1}}, {1, {0}}};  // neither order works
  Coordinator coordinator({"a", "b"}, 2, schedule);
  Planning planning;
  const auto plans = run(coordinator, planning);
  EXPECT_EQ(coordinator.reorders(), 1);
  EXPECT_EQ(coordinator.order(), (std::vector<int>{1, 0}));
  EXPECT_EQ(plans[1].status, Status::solved);
  EXPECT_EQ(plans[0].status, Status::unscheduled);
  EXPECT_EQ(plans[0].message, "task 'a': blocked");
  EXPECT_TRUE(plans[0].subtasks.empty());
}

TEST(CoordinatorPolicy, WhereNoOrderHelpsTheTaskIsTriedWithoutTheRobotsWhoseLegsFailed) {
  ScriptedSchedule schedule;
  schedule.failing_robots = {0, 1};
  Coordinator coordinator({"a"}, 3, schedule);
  Planning planning;
  const auto plans = run(coordinator, planning);
  EXPECT_EQ(plans[0].status, Status::solved);
  EXPECT_EQ(plans[0].subtasks.at(0).robot, 2);
  ASSERT_EQ(planning.exclusions.size(), 3u);
  EXPECT_EQ(planning.exclusions[1], (std::vector<char>{1, 0, 0}));
  EXPECT_EQ(planning.exclusions[2], (std::vector<char>{1, 1, 0}));
}

TEST(CoordinatorPolicy, AfterTwoExclusionsTheFirstFailureIsReportedAndTheNextTaskStartsAfresh) {
  ScriptedSchedule schedule;
  schedule.failing_robots = {0, 1, 2};
  Coordinator coordinator({"a", "b"}, 4, schedule);
  Planning planning;
  const auto plans = run(coordinator, planning);
  static_assert(Coordinator::kMaxExclusions == 2);
  EXPECT_EQ(plans[0].status, Status::unscheduled);
  EXPECT_EQ(plans[0].message, "task 'a': robot 0");  // the first failure, not the last
  EXPECT_TRUE(plans[0].subtasks.empty());
  // Robot 3 is never tried for a; task b starts with every robot again.
  EXPECT_EQ(planning.calls, (std::vector<int>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(planning.exclusions[3], (std::vector<char>{0, 0, 0, 0}));
  EXPECT_EQ(plans[1].message, "task 'b': robot 0");
}

TEST(CoordinatorPolicy, AStopLeavesTheTasksNotDoneUnplannedWithItsStatus) {
  ScriptedSchedule schedule;
  std::vector<std::pair<std::string, int>> progress;
  planner::CoordinatorOptions options;
  options.progress = [&](const planner::PlanProgress& p) { progress.emplace_back(p.stage, p.tasks_done); };
  Coordinator coordinator({"a", "b", "c"}, 1, schedule, options);
  Planning planning;
  planning.stop_at = 1;
  const auto plans = run(coordinator, planning);
  EXPECT_EQ(coordinator.stopped(), Status::timeout);
  EXPECT_EQ(plans[0].status, Status::solved);
  EXPECT_EQ(plans[1].status, Status::timeout);
  EXPECT_EQ(plans[2].status, Status::timeout);
  EXPECT_EQ(plans[2].task, 2);
  const std::vector<std::pair<std::string, int>> expected{
      {"planning", 0}, {"scheduling", 0}, {"scheduling", 1}, {"planning", 1}};
  EXPECT_EQ(progress, expected);
}

TEST(CoordinatorPolicy, TheImprovementGivesTheLastTaskToAnIdleRobot) {
  // The greedy pass gives both tasks robot 0 (the first one free): b is
  // dropped off at 20 s while robot 1 stands idle.
  ScriptedSchedule schedule;
  Coordinator coordinator({"a", "b"}, 2, schedule, improving(8));
  Planning planning;
  search::Fleet fleet;
  const auto plans = coordinator.run(std::ref(planning), fleet, {});
  EXPECT_EQ(plans[0].subtasks[0].robot, 0);
  EXPECT_EQ(plans[1].subtasks[0].robot, 1);
  EXPECT_EQ(schedule.dropoff_of(1), 10.0);
  EXPECT_EQ(coordinator.improvement().makespan_before, 20.0);
  // The kept candidate, then one more (b without robot 1: back on robot 0,
  // 20 s) that is put back; then no robot of the last task is left to try.
  EXPECT_EQ(coordinator.improvement().iterations, 2);
  EXPECT_EQ(coordinator.improvement().accepted, 1);
  EXPECT_EQ(schedule.scheduled, (std::vector<int>{0, 1}));
  EXPECT_EQ(planning.calls, (std::vector<int>{0, 1, 1, 1}));
}

TEST(CoordinatorPolicy, TheImprovementStopsAtItsBudgetAndWithoutItNothingChanges) {
  for (const long budget : {0L, 1L}) {
    ScriptedSchedule schedule;
    Coordinator coordinator({"a", "b"}, 2, schedule, improving(budget));
    Planning planning;
    search::Fleet fleet;
    const auto plans = coordinator.run(std::ref(planning), fleet, {});
    EXPECT_EQ(coordinator.improvement().iterations, budget);
    EXPECT_EQ(plans[1].subtasks[0].robot, budget == 0 ? 0 : 1);
  }
}

TEST(CoordinatorPolicy, AStopWhileImprovingKeepsTheBestScheduleSoFar) {
  ScriptedSchedule schedule;
  Coordinator coordinator({"a", "b"}, 2, schedule, improving(8));
  Planning planning;
  planning.stop_at = 2;  // the first candidate's planning
  search::Fleet fleet;
  const auto plans = coordinator.run(std::ref(planning), fleet, {});
  EXPECT_FALSE(coordinator.stopped());  // the tasks were all planned before
  EXPECT_EQ(plans[1].status, Status::solved);
  EXPECT_EQ(plans[1].subtasks[0].robot, 0);
  EXPECT_EQ(schedule.scheduled, (std::vector<int>{0, 1}));
  EXPECT_EQ(schedule.dropoff_of(1), 20.0);
}

// A rebid that gives the subtask the robot finishing soonest by a table of
// each task's time per robot, after the robot is free; counts its calls.
struct TableRebid {
  std::map<int, std::map<int, double>> time;  // task -> robot -> seconds
  int calls = 0;
  bool operator()(TaskPlan& plan, search::Fleet& fleet) {
    ++calls;
    int best = -1;
    double finish = 0.0;
    for (const auto& [robot, t] : time.at(plan.task)) {
      if (!fleet.excluded.empty() && fleet.excluded[robot]) continue;
      const double f = fleet.free_at[robot] + t;
      if (best < 0 || f < finish) best = robot, finish = f;
    }
    if (best < 0) return false;
    plan.subtasks[0].robot = best;
    plan.estimated_finish = finish;
    return true;
  }
};

planner::CoordinatorOptions by_regret(TableRebid& table) {
  planner::CoordinatorOptions options;
  options.regret = planner::RegretOptions{std::ref(table), {}, {}};
  return options;
}

TEST(CoordinatorPolicy, RegretInsertionTriesFirstTheTaskWhoseSecondBestIsWorst) {
  // Without robot 0, b would end at 50 s and a at 12 s; c without robot 2 at 30 s.
  ScriptedSchedule schedule;
  Planning planning;
  TableRebid table;
  table.time = {{0, {{0, 10.0}, {1, 12.0}}}, {1, {{0, 10.0}, {1, 50.0}}}, {2, {{2, 5.0}, {1, 30.0}}}};
  Coordinator coordinator({"a", "b", "c"}, 3, schedule, by_regret(table));
  const auto plans = run(coordinator, planning);
  EXPECT_EQ(coordinator.order(), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(schedule.scheduled, (std::vector<int>{1, 2, 0}));
  // Each flow searched once, in task order; the rest is auctions.
  EXPECT_EQ(planning.calls, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(plans[1].subtasks[0].robot, 0);
  EXPECT_EQ(plans[2].subtasks[0].robot, 2);
  EXPECT_EQ(plans[0].subtasks[0].robot, 1);  // robot 0 is busy until 10 s: robot 1 ends a at 12 s
  // Bids: 2 per task at first; after b, a's again (robot 0 moved), c's kept;
  // after c, a's kept (robot 2 is not one a looked at); one per task scheduled.
  EXPECT_EQ(table.calls, 6 + 1 + 2 + 1 + 1);
}

TEST(CoordinatorPolicy, RegretInsertionKeepsAPriorityGiven) {
  // By regret a goes first (without robot 0 it would end at 60 s, b at 20 s);
  // then b is blocked by the robot a moved, so b is given priority over a,
  // and stays first although a's regret is larger.
  ScriptedSchedule schedule;
  schedule.moves = {{0, {5}}};
  schedule.blocked_by = {{1, {0}}};
  Planning planning;
  TableRebid table;
  table.time = {{0, {{0, 10.0}, {1, 60.0}}}, {1, {{0, 10.0}, {1, 20.0}}}};
  Coordinator coordinator({"a", "b"}, 3, schedule, by_regret(table));
  const auto plans = run(coordinator, planning);
  EXPECT_EQ(coordinator.reorders(), 1);
  EXPECT_TRUE(coordinator.gave_priority(1, 0));
  EXPECT_EQ(coordinator.order(), (std::vector<int>{1, 0}));
  EXPECT_EQ(schedule.scheduled, (std::vector<int>{1, 0}));
  EXPECT_EQ(plans[0].status, Status::solved);
  EXPECT_EQ(plans[1].status, Status::solved);
}

}  // namespace
}  // namespace itplan::test
