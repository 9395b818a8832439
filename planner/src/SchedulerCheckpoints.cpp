// schedule::Scheduler behind the coordinator's schedule interface: a saved
// snapshot per checkpoint.
#include <itplan/planner/CoordinatedSchedule.hpp>

#include <utility>

namespace itplan::planner {

SchedulerCheckpoints::SchedulerCheckpoints(schedule::Scheduler& scheduler, std::vector<std::string> robot_names,
                                           std::vector<int> task_ids)
    : scheduler_(scheduler), names_(std::move(robot_names)), ids_(std::move(task_ids)), snapshots_{scheduler.save()} {}

std::optional<schedule::ScheduleFailure> SchedulerCheckpoints::add_task(int task,
                                                                        const std::vector<search::Subtask>& subtasks,
                                                                        const core::StopCondition& stop) {
  return scheduler_.add_task(id(task), subtasks, names_, stop);
}

void SchedulerCheckpoints::rewind(int k) {
  scheduler_.restore(snapshots_[k]);
  snapshots_.resize(k + 1);
}

void SchedulerCheckpoints::stash(int k) { stash_ = {k, {snapshots_.begin() + k, snapshots_.end()}, scheduler_.save()}; }

void SchedulerCheckpoints::unstash() {
  snapshots_.resize(stash_.from);
  for (auto& c : stash_.checkpoints) snapshots_.push_back(std::move(c));
  scheduler_.restore(std::move(stash_.now));
  stash_ = {};
}

bool SchedulerCheckpoints::moved_after(int k, int robot) const {
  const auto& a = snapshots_[k].trajectories[robot].points();
  const auto& b = snapshots_[k + 1].trajectories[robot].points();
  return a.size() != b.size() || a.back().t != b.back().t;
}

}  // namespace itplan::planner
