// The coordinator: which task's robots yield to which (QueryContext calls it
// for a batch plan and a session; planner/src/Coordinator.cpp says how). It
// tries the tasks in a TaskOrder, one position after another, with a
// checkpoint of the schedule before each. Its policies are parts: which task
// goes next (RegretInsertion, or the query's order), what is done when one
// cannot be scheduled (PriorityRepair), and the improvement loop after the
// first pass (planner/src/Improvement.cpp). It plans through a callable and
// schedules through a CoordinatedSchedule, so that each policy can be tested
// with a schedule scripted to fail.
// Not in the paper: the paper plans one task; the coordination is in the
// spirit of Priority-Based Search (Ma et al., AAAI 2019).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/planner/CoordinatedSchedule.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/planner/Planner.hpp>  // PlanProgress
#include <itplan/planner/PriorityRepair.hpp>
#include <itplan/planner/RegretInsertion.hpp>
#include <itplan/planner/TaskOrder.hpp>

#include <functional>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace itplan::planner {

struct CoordinatorOptions {
  std::function<void(const PlanProgress&)> progress;
  // Regret insertion chooses the next task; none: the query's order.
  std::optional<RegretOptions> regret;
  // Candidate schedules the improvement loop may make after the first pass; 0: none.
  long improvement_iterations = 0;
  // Per robot, or empty: robots that may not be given any task (an online
  // session's robots down for good).
  std::vector<char> unavailable;
  // Per robot, or empty: robots that hold a payload already (search::Fleet::reserved).
  std::vector<char> reserved;
};

class Coordinator {
 public:
  using PlanTask = PlanTaskFn;
  using Rebid = RebidFn;
  static constexpr int kMaxExclusions = PriorityRepair::kMaxExclusions;

  Coordinator(std::vector<std::string> task_names, int robots, CoordinatedSchedule& schedule,
              CoordinatorOptions options = {});

  // Plans and schedules every task: their plans in task order. When `stop`
  // fires, the tasks not yet done are unplanned with its status. Then the
  // improvement loop, within its budget.
  std::vector<TaskPlan> run(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop);

  // The order the tasks were last tried in (task indices).
  const std::vector<int>& order() const { return order_.tasks(); }
  // How often a task was given priority over an earlier one.
  long reorders() const { return order_.reorders(); }
  // Whether task `a` was given priority over task `b`.
  bool gave_priority(int a, int b) const { return order_.gave_priority(a, b); }
  // Each task's flow as first searched by regret insertion, where it was.
  const std::vector<std::optional<TaskPlan>>& flows() const;
  // The stop's status, when one ended the first pass.
  std::optional<Status> stopped() const { return stopped_; }
  double scheduling_s() const { return scheduling_s_; }
  const ImprovementStats& improvement() const { return improvement_; }

 private:
  // Plans and schedules from pos_ on; throws core::Stopped.
  void advance(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop);
  // Large neighbourhood search (planner/src/Improvement.cpp): the task
  // dropped off last is planned again without one of its robots, and the
  // tasks after it again; kept when fewer tasks are left unscheduled, or the
  // makespan, then the sum of dropoff times, falls. A stop ends it, keeping
  // the best so far.
  void improve(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop);
  // (unscheduled tasks, makespan, sum of dropoffs): less is better.
  std::tuple<int, double, double> score() const;
  void load_fleet(search::Fleet& fleet) const;
  // Schedules a solved plan: true when the task is done at this position
  // (scheduled, or given up on), false when the search goes on from pos_.
  bool schedule(TaskPlan& plan, int task, const core::StopCondition& stop);
  // Puts the task at pos_ before the one at `to`, and rewinds to there.
  void give_priority(int to);
  void next_position();
  void report(const char* stage, int done) const;

  std::vector<std::string> task_names_;
  CoordinatedSchedule& schedule_;
  CoordinatorOptions options_;
  TaskOrder order_;
  PriorityRepair repair_;
  std::optional<RegretInsertion> regret_;
  std::vector<std::optional<TaskPlan>> no_flows_;  // flows() without regret insertion
  std::vector<std::optional<TaskPlan>> plans_;
  int pos_ = 0;
  int floor_ = 0;        // no reordering before this position (the improvement's tail)
  bool pinned_ = false;  // the task at pos_ was given priority: it stays there
  std::optional<Status> stopped_;
  double scheduling_s_ = 0.0;
  ImprovementStats improvement_;
};

}  // namespace itplan::planner
