// What the coordinator does when a solved task cannot be scheduled
// (planner/src/PriorityRepair.cpp says why): the task goes before the
// earlier one that moved a robot in its way, or is tried again without the
// robot whose leg failed.
#pragma once

#include <itplan/planner/CoordinatedSchedule.hpp>
#include <itplan/planner/TaskOrder.hpp>

#include <optional>
#include <vector>

namespace itplan::planner {

class PriorityRepair {
 public:
  // Robots one task is tried without, one after another, where no other order helps.
  static constexpr int kMaxExclusions = 2;

  PriorityRepair(int tasks, int robots);

  // The position of the latest earlier task, from `floor` up to before
  // `position`, that last moved one of the blockers, if the task at
  // `position` may still be put before it; else none.
  std::optional<int> reorder_target(const schedule::ScheduleFailure& failure, const TaskOrder& order, int position,
                                    int floor, const CoordinatedSchedule& schedule) const;
  // Excludes the robot whose leg failed, if allowed, keeping the first failure.
  bool try_without(int robot, const TaskPlan& failed);
  void exclude(int robot) { excluded_[robot] = 1; }
  // Robots the task at the current position may not use.
  const std::vector<char>& excluded() const { return excluded_; }
  bool any_excluded() const;
  // The current position's first schedule failure, once some robot is excluded.
  std::optional<TaskPlan>& first_failure() { return first_failure_; }
  // A new position: nothing excluded.
  void clear();

 private:
  long max_reorders_;
  std::vector<char> excluded_;
  std::optional<TaskPlan> first_failure_;
};

}  // namespace itplan::planner
