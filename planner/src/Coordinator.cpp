// The coordinator's loop. The query's order comes first, or regret
// insertion's choice where nothing holds a task at its position. Each
// position's task is planned with the fleet as the schedule leaves it and
// scheduled around everything before it; when that fails, PriorityRepair
// either puts it before an earlier task (the schedule is rewound to there
// and planned again in the new order; the tasks before are kept) or has it
// tried without a robot. A task given up on is reported `unscheduled` with
// the robots in its way.
#include <itplan/planner/Coordinator.hpp>

#include <chrono>
#include <utility>

namespace itplan::planner {

Coordinator::Coordinator(std::vector<std::string> task_names, int robots, CoordinatedSchedule& schedule,
                         CoordinatorOptions options)
    : task_names_(std::move(task_names)),
      schedule_(schedule),
      options_(std::move(options)),
      order_(static_cast<int>(task_names_.size())),
      repair_(static_cast<int>(task_names_.size()), robots),
      no_flows_(task_names_.size()),
      plans_(task_names_.size()) {
  if (options_.regret && options_.regret->rebid)
    regret_.emplace(std::move(*options_.regret), static_cast<int>(task_names_.size()));
  options_.regret.reset();
}

const std::vector<std::optional<TaskPlan>>& Coordinator::flows() const {
  return regret_ ? regret_->flows() : no_flows_;
}

void Coordinator::report(const char* stage, int done) const {
  if (!options_.progress) return;
  options_.progress({stage, done, order_.size(), schedule_.legs(), order_.reorders()});
}

void Coordinator::next_position() {
  repair_.clear();
  pinned_ = false;
}

void Coordinator::load_fleet(search::Fleet& fleet) const {
  fleet.excluded = repair_.excluded();
  for (std::size_t r = 0; r < options_.unavailable.size() && r < fleet.excluded.size(); ++r)
    fleet.excluded[r] = fleet.excluded[r] || options_.unavailable[r];
  fleet.reserved = options_.reserved;
  fleet.at.clear();
  fleet.free_at.clear();
  for (int r = 0; r < static_cast<int>(fleet.excluded.size()); ++r) {
    fleet.at.push_back(schedule_.parked_at(r));
    fleet.free_at.push_back(schedule_.free_at(r));
  }
}

void Coordinator::give_priority(int to) {
  order_.give_priority(pos_, to);
  for (int p = to; p <= pos_; ++p) plans_[order_[p]].reset();
  schedule_.rewind(to);
  pos_ = to;
  next_position();
  pinned_ = true;
}

bool Coordinator::schedule(TaskPlan& plan, int task, const core::StopCondition& stop) {
  report("scheduling", pos_);
  const auto t0 = std::chrono::steady_clock::now();
  const auto failure = schedule_.add_task(task, plan.subtasks, stop);
  scheduling_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!failure) return true;
  // Give this task priority over the latest earlier one that last moved a robot in its way.
  if (const auto to = repair_.reorder_target(*failure, order_, pos_, floor_, schedule_)) {
    give_priority(*to);
    return false;
  }
  plan.status = Status::unscheduled;
  plan.message = "task '" + task_names_[task] + "': " + failure->message;
  plan.subtasks.clear();
  // Else the same task once more without the robot whose leg failed.
  if (repair_.try_without(failure->robot, plan)) return false;
  if (repair_.first_failure()) plan = std::move(*repair_.first_failure());
  return true;
}

void Coordinator::advance(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop) {
  const int n = order_.size();
  while (pos_ < n) {
    // Chosen by regret where nothing holds the task at pos_ there (a priority, robots excluded).
    const bool choose = regret_ && !pinned_ && !repair_.any_excluded();
    if (choose) regret_->choose_next(order_, pos_, schedule_, plan_task, fleet, [&] { load_fleet(fleet); });
    const int i = order_[pos_];
    load_fleet(fleet);
    report("planning", pos_);
    TaskPlan plan = choose ? regret_->flow_for(i, plan_task, fleet) : plan_task(i, fleet);
    if (plan.status != Status::solved && repair_.first_failure()) {
      plan =
          std::move(*repair_.first_failure());  // without those robots there is no flow: the schedule's reason stands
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

std::vector<TaskPlan> Coordinator::run(const PlanTask& plan_task, search::Fleet& fleet,
                                       const core::StopCondition& stop) {
  const int n = order_.size();
  try {
    advance(plan_task, fleet, stop);
  } catch (const core::Stopped& e) {
    stopped_ = status_of(e.reason);
  }
  improvement_.makespan_before = std::get<1>(score());
  if (!stopped_ && options_.improvement_iterations > 0) improve(plan_task, fleet, stop);
  std::vector<TaskPlan> plans;
  for (int i = 0; i < n; ++i)
    plans.push_back(plans_[i] ? std::move(*plans_[i]) : unplanned_task(i, task_names_[i], *stopped_));
  return plans;
}

}  // namespace itplan::planner
