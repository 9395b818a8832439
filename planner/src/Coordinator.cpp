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
#include <itplan/planner/Planner.hpp>

#include <algorithm>
#include <chrono>
#include <set>
#include <utility>

namespace itplan::planner {
namespace {

using Clock = std::chrono::steady_clock;
// Robots a task is tried without, one after another, where no other order helps.
constexpr int kMaxExclusions = 2;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Whether the robot's trajectory is not the same in the two snapshots.
bool moved_between(const schedule::Scheduler::Snapshot& before, const schedule::Scheduler::Snapshot& after, int robot) {
  const auto& a = before.trajectories[robot].points();
  const auto& b = after.trajectories[robot].points();
  return a.size() != b.size() || a.back().t != b.back().t;
}

}  // namespace

long Planner::coordinate(const std::vector<scenario::Task>& tasks, const PlanRequest& request, search::Fleet& fleet,
                         const std::vector<std::string>& names, graph::EdgeValidator& validator,
                         schedule::Scheduler& scheduler, PlanResult& result, const geometry::StopCondition& stop) {
  const int n = static_cast<int>(tasks.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::vector<std::optional<TaskPlan>> plans(n);
  // snapshots[p]: the schedule before the task at position p.
  std::vector<schedule::Scheduler::Snapshot> snapshots{scheduler.save()};
  std::set<std::pair<int, int>> before;  // (a, b): task a keeps priority over task b
  long reorders = 0;
  const long max_reorders = 2L * n + 8;
  PlanProgress progress{"planning", 0, n, 0, 0};
  const auto report = [&](const char* stage, int done) {
    if (!request.progress) return;
    progress.stage = stage, progress.tasks_done = done;
    progress.legs = scheduler.stats().legs, progress.reorders = reorders;
    request.progress(progress);
  };
  // Robots the task at `pos` may not use, after its schedule failed on their
  // legs, and that first failure (kept when no flow is left without them).
  std::vector<char> excluded(names.size(), 0);
  std::optional<TaskPlan> first_failure;
  const auto next_position = [&] {
    std::fill(excluded.begin(), excluded.end(), 0);
    first_failure.reset();
  };
  // The position of the latest earlier task that last moved one of the
  // blockers, if task i may still be put before it; else -1.
  const auto reorder_target = [&](const schedule::ScheduleFailure& failure, int pos, int i) {
    if (reorders >= max_reorders) return -1;
    for (const int blocker : failure.blockers)
      for (int q = pos - 1; q >= 0; --q) {
        if (!moved_between(snapshots[q], snapshots[q + 1], blocker)) continue;
        const int j = order[q];
        if (before.count({j, i}) == 0 && before.count({i, j}) == 0) return q;
        break;  // only the task that last moved it
      }
    return -1;
  };
  std::optional<Status> stopped;
  int pos = 0;
  while (pos < n) {
    const int i = order[pos];
    fleet.excluded = excluded;
    fleet.at.clear();
    fleet.free_at.clear();
    for (std::size_t r = 0; r < names.size(); ++r) {
      fleet.at.push_back(scheduler.parked_at(static_cast<int>(r)));
      fleet.free_at.push_back(scheduler.free_at(static_cast<int>(r)));
    }
    try {
      report("planning", pos);
      TaskPlan plan = plan_task(tasks, i, request.method, fleet, validator, result.stats, stop);
      if (plan.status != Status::solved && first_failure) {
        plan = std::move(*first_failure);  // without those robots there is no flow: the schedule's reason stands
      } else if (plan.status == Status::solved) {
        report("scheduling", pos);
        const auto t0 = Clock::now();
        const auto failure = scheduler.add_task(i, plan.subtasks, names, stop);
        result.stats.schedule_s += since(t0);
        if (failure) {
          // Give this task priority over the latest earlier one that last moved a robot in its way.
          if (const int to = reorder_target(*failure, pos, i); to >= 0) {
            before.insert({i, order[to]});
            std::rotate(order.begin() + to, order.begin() + pos, order.begin() + pos + 1);
            for (int p = to; p <= pos; ++p) plans[order[p]].reset();
            scheduler.restore(snapshots[to]);
            snapshots.resize(to + 1);
            pos = to;
            ++reorders;
            next_position();
            continue;
          }
          plan.status = Status::unscheduled;
          plan.message = "task '" + tasks[i].name + "': " + failure->message;
          plan.subtasks.clear();
          // Else the same task once more without the robot whose leg failed.
          const int r = failure->robot;
          if (r >= 0 && !excluded[r] && std::count(excluded.begin(), excluded.end(), 1) < kMaxExclusions) {
            excluded[r] = 1;
            if (!first_failure) first_failure = plan;
            continue;
          }
          if (first_failure) plan = std::move(*first_failure);
        }
      }
      plans[i] = std::move(plan);
    } catch (const geometry::Stopped& e) {
      stopped = status_of(e.reason);
      break;
    }
    ++pos;
    next_position();
    snapshots.push_back(scheduler.save());
    report("scheduling", pos);
  }
  for (int i = 0; i < n; ++i) {
    if (!plans[i]) plans[i] = unplanned_task(i, tasks[i].name, *stopped);
    const Status s = plans[i]->status;
    if (s == Status::infeasible || (s == Status::unscheduled && result.status == Status::solved)) result.status = s;
    result.tasks.push_back(std::move(*plans[i]));
  }
  if (stopped) result.status = *stopped;
  return reorders;
}

}  // namespace itplan::planner
