// The coordinator: which task's robots yield to which (Planner::plan calls
// it; planner/src/Coordinator.cpp says how and why). It holds the order the
// tasks are tried in, the schedule's checkpoint before each position, the
// priorities added so far and the robots the current task is tried without.
// It plans through a callable and schedules through a CoordinatedSchedule,
// so that its policy can be tested with a schedule scripted to fail.
// Not in the paper: the paper plans one task; the coordination is in the
// spirit of Priority-Based Search (Ma et al., AAAI 2019).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/schedule/Schedule.hpp>
#include <itplan/search/Auction.hpp>

#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace itplan::planner {

// The schedule as the coordinator drives it: tasks added one after another,
// a checkpoint after each, rewinds to one. Checkpoint 0 is the start.
class CoordinatedSchedule {
 public:
  virtual ~CoordinatedSchedule() = default;
  // Where the robot stands once everything scheduled so far is done, and from when.
  virtual graph::VertexId parked_at(int robot) const = 0;
  virtual double free_at(int robot) const = 0;
  virtual long legs() const = 0;  // planned so far, for progress
  // Adds the task after everything so far; on failure nothing changes.
  virtual std::optional<schedule::ScheduleFailure> add_task(int task, const std::vector<search::Subtask>& subtasks,
                                                            const core::StopCondition& stop) = 0;
  // Appends a checkpoint of the schedule as it is now.
  virtual void checkpoint() = 0;
  // Back to checkpoint `k`; later checkpoints are dropped.
  virtual void rewind(int k) = 0;
  // Whether the robot's trajectory changed between checkpoints k and k + 1.
  virtual bool moved_after(int k, int robot) const = 0;
  // When the task's payload is dropped off; negative when it is not scheduled.
  virtual double dropoff_of(int task) const = 0;
  // Keeps checkpoints k on and the schedule as it is now, to put back
  // (unstash) after trying something else from checkpoint k.
  virtual void stash(int k) = 0;
  virtual void unstash() = 0;
};

// schedule::Scheduler as the coordinator drives it.
class SchedulerCheckpoints final : public CoordinatedSchedule {
 public:
  // `task_ids[i]`: the scheduler's index of the coordinator's task i (an
  // online session plans some of its tasks at a time); empty: the same.
  SchedulerCheckpoints(schedule::Scheduler& scheduler, std::vector<std::string> robot_names,
                       std::vector<int> task_ids = {});
  graph::VertexId parked_at(int robot) const override { return scheduler_.parked_at(robot); }
  double free_at(int robot) const override { return scheduler_.free_at(robot); }
  long legs() const override { return scheduler_.stats().legs; }
  std::optional<schedule::ScheduleFailure> add_task(int task, const std::vector<search::Subtask>& subtasks,
                                                    const core::StopCondition& stop) override;
  // Checkpoint 0 (the schedule as it was given) and one after each position tried so far.
  const std::vector<schedule::Scheduler::Snapshot>& checkpoints() const { return snapshots_; }
  void checkpoint() override { snapshots_.push_back(scheduler_.save()); }
  void rewind(int k) override;
  bool moved_after(int k, int robot) const override;
  double dropoff_of(int task) const override { return scheduler_.dropoff_of(id(task)); }
  void stash(int k) override;
  void unstash() override;

 private:
  int id(int task) const { return ids_.empty() ? task : ids_[task]; }

  schedule::Scheduler& scheduler_;
  std::vector<std::string> names_;
  std::vector<int> ids_;
  std::vector<schedule::Scheduler::Snapshot> snapshots_;
  struct Stash {
    int from = 0;
    std::vector<schedule::Scheduler::Snapshot> checkpoints;
    schedule::Scheduler::Snapshot now;
  } stash_;
};

class Coordinator {
 public:
  // Plans task `task`'s flow and robots with the fleet as it stands (its
  // robots parked where the schedule leaves them, some excluded).
  using PlanTask = std::function<TaskPlan(int task, search::Fleet& fleet)>;
  // Gives a planned flow's subtasks robots again (the auction alone) with the
  // fleet as it stands; false when some subtask finds none.
  using Rebid = std::function<bool(TaskPlan& plan, search::Fleet& fleet)>;
  // Robots one task is tried without, one after another, where no other order helps.
  static constexpr int kMaxExclusions = 2;

  Coordinator(std::vector<std::string> task_names, int robots, CoordinatedSchedule& schedule,
              std::function<void(const PlanProgress&)> progress = {});

  // Plans and schedules every task: their plans in task order. When `stop`
  // fires, the tasks not yet done are unplanned with its status (stopped()).
  // Then up to `improvement_iterations` candidate schedules (improve()).
  std::vector<TaskPlan> run(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop,
                            long improvement_iterations = 0);
  // Regret insertion (planner/src/Insertion.cpp): with a rebid, the task
  // tried next is not the next in order but the one whose dropoff without
  // one of its best robots would be latest; each task's flow is searched
  // once and auctioned again as the fleet moves.
  void set_rebid(Rebid rebid) { rebid_ = std::move(rebid); }
  // Each task's release time (none: all 0): regret insertion ranks by the
  // second-best service time (dropoff - release), so a task released late
  // does not go first only for its late dropoffs.
  void set_releases(std::vector<double> releases) {
    releases_ = std::move(releases);
    timed_ = std::any_of(releases_.begin(), releases_.end(), [](double r) { return r > 0.0; });
  }
  // Flows searched before (by an online session's earlier replanning), by
  // task: regret insertion only auctions them again.
  void set_flows(std::vector<std::optional<TaskPlan>> flows) { flows_ = std::move(flows); }
  // Each task's flow as first searched (regret insertion), where it was.
  const std::vector<std::optional<TaskPlan>>& flows() const { return flows_; }

  // The order the tasks were last tried in (task indices).
  const std::vector<int>& order() const { return order_; }
  // How often a task was given priority over an earlier one.
  long reorders() const { return reorders_; }
  // Whether task `a` was given priority over task `b`.
  bool gave_priority(int a, int b) const { return before_.count({a, b}) > 0; }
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
  void improve(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop, long iterations);
  // (unscheduled tasks, makespan, sum of dropoffs): less is better.
  std::tuple<int, double, double> score() const;
  void load_fleet(search::Fleet& fleet) const;
  // Schedules a solved plan: true when the task is done at this position
  // (scheduled, or given up on), false when the search goes on from pos_.
  bool schedule(TaskPlan& plan, int task, const core::StopCondition& stop);
  // The position of the latest earlier task that last moved one of the
  // blockers, if `task` may still be put before it; else none.
  std::optional<int> reorder_target(const schedule::ScheduleFailure& failure, int task) const;
  // Puts the task at pos_ before the one at `to`, and rewinds to there.
  void give_priority(int to);
  // The task at pos_ once more without the robot whose leg failed, if allowed.
  bool try_without(int robot, const TaskPlan& failed);
  void next_position();
  void report(const char* stage, int done) const;
  // Regret insertion: moves the task to try next to pos_.
  void choose_next(const PlanTask& plan_task, search::Fleet& fleet);
  // The task's flow as first searched, given robots for the fleet as it stands.
  TaskPlan rebid_flow(int task, const PlanTask& plan_task, search::Fleet& fleet);
  // Whether task t may be tried at pos_: no task it must follow is still to come.
  bool may_go_next(int t) const;

  std::vector<std::string> task_names_;
  CoordinatedSchedule& schedule_;
  std::function<void(const PlanProgress&)> progress_;
  std::vector<int> order_;
  std::vector<std::optional<TaskPlan>> plans_;
  std::set<std::pair<int, int>> before_;  // (a, b): task a keeps priority over task b
  long reorders_ = 0;
  long max_reorders_ = 0;
  int pos_ = 0;
  // Robots the task at pos_ may not use, after its schedule failed on their
  // legs, and that first failure (kept when no flow is left without them).
  std::vector<char> excluded_;
  std::optional<TaskPlan> first_failure_;
  std::optional<Status> stopped_;
  double scheduling_s_ = 0.0;
  int floor_ = 0;  // no reordering before this position (the improvement's tail)
  ImprovementStats improvement_;
  // Regret insertion: the rebid, each task's flow as first searched, and its
  // last bid with the robots it looked at as they were then (still good while
  // none of them has moved).
  Rebid rebid_;
  std::vector<std::optional<TaskPlan>> flows_;
  struct Bid {
    double best = 0.0;                                             // the auction's dropoff with every robot
    double second = 0.0;                                           // the least without one of the best's robots
    std::vector<std::tuple<int, graph::VertexId, double>> robots;  // (robot, parked at, free at)
  };
  std::vector<std::optional<Bid>> bids_;
  // What regret insertion ranks task t by: its second-best dropoff, or with
  // releases its second-best service time.
  double service_regret(const Bid& bid, int t) const;

  bool pinned_ = false;  // the task at pos_ was given priority: it stays there
  std::vector<double> releases_;
  bool timed_ = false;  // some task is released after 0
};

}  // namespace itplan::planner
