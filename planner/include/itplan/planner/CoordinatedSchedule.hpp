// The schedule as the coordinator drives it (planner/Coordinator.hpp): tasks
// added one after another, a checkpoint after each, rewinds to one. An
// interface, so that the coordinator's policies can be tested with a
// schedule scripted to fail; SchedulerCheckpoints is schedule::Scheduler's.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/schedule/Schedule.hpp>
#include <itplan/search/Auction.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace itplan::planner {

// Plans task `task`'s flow and robots with the fleet as it stands (its
// robots parked where the schedule leaves them, some excluded).
using PlanTaskFn = std::function<TaskPlan(int task, search::Fleet& fleet)>;
// Gives a planned flow's subtasks robots again (the auction alone) with the
// fleet as it stands; false when some subtask finds none.
using RebidFn = std::function<bool(TaskPlan& plan, search::Fleet& fleet)>;

// Checkpoint 0 is the start.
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

}  // namespace itplan::planner
