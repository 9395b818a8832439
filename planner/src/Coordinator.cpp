// The coordinator: which task's robots yield to which. Prioritised planning
// (each task scheduled around everything before it) is incomplete: a fixed
// order fails where a robot parked by an earlier task stands on the only way
// of a later one. In the spirit of Priority-Based Search (Ma, Harabor,
// Stuckey, Li and Koenig, AAAI 2019), the query's order comes first; when a
// task cannot be scheduled, the scheduler names the robots in its way, and
// the task gets priority over the latest earlier task that last moved one of
// them: the schedule is rewound to before that task and planned again from
// there in the new order (the tasks before it are kept, as PBS replans only
// the agents a new priority affects). Priorities added are kept (no task is
// put before one that must precede it), each pair is tried once, and the
// number of reorderings is bounded, so the search ends. Where no earlier
// task moved the robots in the way (they stand at their starts), the task is
// auctioned again without the robot whose leg failed, up to twice. The search
// is greedy (depth first without backtracking), so it is not complete
// either, and a task it gives up on is reported `unscheduled` with the robots
// in its way.
#include <itplan/planner/Coordinator.hpp>

#include <algorithm>
#include <chrono>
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

Coordinator::Coordinator(std::vector<std::string> task_names, int robots, CoordinatedSchedule& schedule,
                         std::function<void(const PlanProgress&)> progress)
    : task_names_(std::move(task_names)),
      schedule_(schedule),
      progress_(std::move(progress)),
      plans_(task_names_.size()),
      max_reorders_(2L * static_cast<long>(task_names_.size()) + 8),
      excluded_(robots, 0),
      flows_(task_names_.size()),
      bids_(task_names_.size()) {
  for (int i = 0; i < static_cast<int>(task_names_.size()); ++i) order_.push_back(i);
}

void Coordinator::report(const char* stage, int done) const {
  if (!progress_) return;
  progress_({stage, done, static_cast<int>(order_.size()), schedule_.legs(), reorders_});
}

void Coordinator::next_position() {
  std::fill(excluded_.begin(), excluded_.end(), 0);
  first_failure_.reset();
  pinned_ = false;
}

void Coordinator::load_fleet(search::Fleet& fleet) const {
  fleet.excluded = excluded_;
  fleet.at.clear();
  fleet.free_at.clear();
  for (int r = 0; r < static_cast<int>(excluded_.size()); ++r) {
    fleet.at.push_back(schedule_.parked_at(r));
    fleet.free_at.push_back(schedule_.free_at(r));
  }
}

std::optional<int> Coordinator::reorder_target(const schedule::ScheduleFailure& failure, int task) const {
  if (reorders_ >= max_reorders_) return std::nullopt;
  for (const int blocker : failure.blockers)
    for (int q = pos_ - 1; q >= floor_; --q) {
      if (!schedule_.moved_after(q, blocker)) continue;
      const int j = order_[q];
      if (before_.count({j, task}) == 0 && before_.count({task, j}) == 0) return q;
      break;  // only the task that last moved it
    }
  return std::nullopt;
}

void Coordinator::give_priority(int to) {
  before_.insert({order_[pos_], order_[to]});
  std::rotate(order_.begin() + to, order_.begin() + pos_, order_.begin() + pos_ + 1);
  for (int p = to; p <= pos_; ++p) plans_[order_[p]].reset();
  schedule_.rewind(to);
  pos_ = to;
  ++reorders_;
  next_position();
  pinned_ = true;
}

bool Coordinator::try_without(int robot, const TaskPlan& failed) {
  if (robot < 0 || excluded_[robot] || std::count(excluded_.begin(), excluded_.end(), 1) >= kMaxExclusions)
    return false;
  excluded_[robot] = 1;
  if (!first_failure_) first_failure_ = failed;
  return true;
}

bool Coordinator::schedule(TaskPlan& plan, int task, const core::StopCondition& stop) {
  report("scheduling", pos_);
  const auto t0 = std::chrono::steady_clock::now();
  const auto failure = schedule_.add_task(task, plan.subtasks, stop);
  scheduling_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!failure) return true;
  // Give this task priority over the latest earlier one that last moved a robot in its way.
  if (const auto to = reorder_target(*failure, task)) {
    give_priority(*to);
    return false;
  }
  plan.status = Status::unscheduled;
  plan.message = "task '" + task_names_[task] + "': " + failure->message;
  plan.subtasks.clear();
  // Else the same task once more without the robot whose leg failed.
  if (try_without(failure->robot, plan)) return false;
  if (first_failure_) plan = std::move(*first_failure_);
  return true;
}

void Coordinator::advance(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop) {
  const int n = static_cast<int>(order_.size());
  while (pos_ < n) {
    // Chosen by regret where nothing holds the task at pos_ there (a priority, robots excluded).
    const bool choose = rebid_ && !pinned_ && std::count(excluded_.begin(), excluded_.end(), 1) == 0;
    if (choose) choose_next(plan_task, fleet);
    const int i = order_[pos_];
    load_fleet(fleet);
    report("planning", pos_);
    TaskPlan plan = choose ? rebid_flow(i, plan_task, fleet) : plan_task(i, fleet);
    if (plan.status != Status::solved && first_failure_) {
      plan = std::move(*first_failure_);  // without those robots there is no flow: the schedule's reason stands
    } else if (plan.status == Status::solved && !schedule(plan, i, stop)) {
      continue;
    }
    plans_[i] = std::move(plan);
    ++pos_;
    next_position();
    schedule_.checkpoint();
    report("scheduling", pos_);
  }
}

std::vector<TaskPlan> Coordinator::run(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop,
                                       long improvement_iterations) {
  const int n = static_cast<int>(order_.size());
  try {
    advance(plan_task, fleet, stop);
  } catch (const core::Stopped& e) {
    stopped_ = status_of(e.reason);
  }
  improvement_.makespan_before = std::get<1>(score());
  if (!stopped_ && improvement_iterations > 0) improve(plan_task, fleet, stop, improvement_iterations);
  std::vector<TaskPlan> plans;
  for (int i = 0; i < n; ++i)
    plans.push_back(plans_[i] ? std::move(*plans_[i]) : unplanned_task(i, task_names_[i], *stopped_));
  return plans;
}

}  // namespace itplan::planner
