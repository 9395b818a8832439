// Prioritised planning (each task scheduled around everything before it) is
// incomplete: a fixed order fails where a robot parked by an earlier task
// stands on the only way of a later one. In the spirit of Priority-Based
// Search (Ma, Harabor, Stuckey, Li and Koenig, AAAI 2019): when a task
// cannot be scheduled, the scheduler names the robots in its way, and the
// task gets priority over the latest earlier task that last moved one of
// them (the coordinator rewinds to before it and plans again from there, as
// PBS replans only the agents a new priority affects). No task is put before
// one that must precede it, each pair is tried once, and the number of
// reorderings is bounded, so the search ends. Where no earlier task moved
// the robots in the way (they stand at their starts), the task is auctioned
// again without the robot whose leg failed, up to twice. The search is
// greedy (depth first without backtracking), so it is not complete either.
#include <itplan/planner/PriorityRepair.hpp>

#include <algorithm>

namespace itplan::planner {

PriorityRepair::PriorityRepair(int tasks, int robots)
    : max_reorders_(2L * static_cast<long>(tasks) + 8), excluded_(robots, 0) {}

std::optional<int> PriorityRepair::reorder_target(const schedule::ScheduleFailure& failure, const TaskOrder& order,
                                                  int position, int floor, const CoordinatedSchedule& schedule) const {
  if (order.reorders() >= max_reorders_) return std::nullopt;
  const int task = order[position];
  for (const int blocker : failure.blockers)
    for (int q = position - 1; q >= floor; --q) {
      if (!schedule.moved_after(q, blocker)) continue;
      const int j = order[q];
      if (!order.gave_priority(j, task) && !order.gave_priority(task, j)) return q;
      break;  // only the task that last moved it
    }
  return std::nullopt;
}

bool PriorityRepair::try_without(int robot, const TaskPlan& failed) {
  if (robot < 0 || excluded_[robot] || std::count(excluded_.begin(), excluded_.end(), 1) >= kMaxExclusions)
    return false;
  excluded_[robot] = 1;
  if (!first_failure_) first_failure_ = failed;
  return true;
}

bool PriorityRepair::any_excluded() const { return std::count(excluded_.begin(), excluded_.end(), 1) > 0; }

void PriorityRepair::clear() {
  std::fill(excluded_.begin(), excluded_.end(), 0);
  first_failure_.reset();
}

}  // namespace itplan::planner
