// The coordinator's improvement loop: large neighbourhood search (Shaw
// 1998) over the assignment, each candidate scheduled for real. The greedy
// first pass gives each task, in turn, the robots that finish it soonest
// then; the task whose payload arrives last is often late because a robot
// it took was busy before, while another stood idle. So: the task dropped
// off last, or an earlier task that used one of its robots, is auctioned
// again without that robot (the last task's robots in turn, each from the
// latest task that used it back, among the last kMaxTail of the order), or
// the last task is put before that earlier one, and the tasks after it in
// the order are planned and scheduled again around it. A candidate is kept when it leaves fewer
// tasks unscheduled, or the makespan, then the sum of the dropoff times, is lower; else the schedule is put back as it
// was. The loop ends when no candidate helps, after `iterations` candidates, or when the stop condition fires (the best
// schedule so far is kept). Deterministic: the same inputs give the same candidates in the same order.
#include <itplan/planner/Coordinator.hpp>

#include <algorithm>

namespace itplan::planner {
namespace {

// Tasks planned again at most per candidate: in a large fleet the last
// payload's robots may have served a task early in the order, and planning
// the whole order again per candidate would cost more than it gains.
constexpr int kMaxTail = 6;

}  // namespace

std::tuple<int, double, double> Coordinator::score() const {
  int unscheduled = 0;
  double makespan = 0.0, sum = 0.0;
  for (int t = 0; t < static_cast<int>(plans_.size()); ++t) {
    if (!plans_[t] || plans_[t]->status != Status::solved) {
      ++unscheduled;
      continue;
    }
    const double d = schedule_.dropoff_of(t);
    makespan = std::max(makespan, d);
    sum += d;
  }
  return {unscheduled, makespan, sum};
}

void Coordinator::improve(const PlanTask& plan_task, search::Fleet& fleet, const core::StopCondition& stop) {
  const long iterations = options_.improvement_iterations;
  const int n = order_.size();
  for (;;) {
    // The position of the task dropped off last (the later position on a tie).
    int last = -1;
    double latest = -1.0;
    for (int p = 0; p < n; ++p) {
      const auto& plan = plans_[order_[p]];
      if (!plan || plan->status != Status::solved) continue;
      const double d = schedule_.dropoff_of(order_[p]);
      if (d >= latest) latest = d, last = p;
    }
    if (last < 0) return;
    // Candidates: each robot of that task taken out of it, or out of an
    // earlier task that kept it busy before (latest first); and the task
    // itself put before that earlier task (which then waits for the robot).
    struct Candidate {
      int from, robot;
      bool move;  // the task at `last` tried at `from` instead, with every robot
      bool operator==(const Candidate&) const = default;
    };
    std::vector<Candidate> candidates;
    for (const auto& s : plans_[order_[last]]->subtasks)
      for (int p = last; p >= std::max(0, n - kMaxTail); --p) {
        const auto& plan = plans_[order_[p]];
        if (!plan || plan->status != Status::solved) continue;
        const bool uses = std::any_of(plan->subtasks.begin(), plan->subtasks.end(),
                                      [&](const search::Subtask& x) { return x.robot == s.robot; });
        if (!uses) continue;
        // The last task may move before p unless a task from p on must precede it.
        bool may_move = p < last;
        for (int q = p; q < last && may_move; ++q) may_move = !order_.gave_priority(order_[q], order_[last]);
        for (const Candidate c : {Candidate{p, s.robot, false}, Candidate{p, -1, true}}) {
          if (c.move && !may_move) continue;
          if (std::find(candidates.begin(), candidates.end(), c) == candidates.end()) candidates.push_back(c);
        }
      }
    const auto best = score();
    bool kept = false;
    for (const auto& [from, robot, move] : candidates) {
      if (improvement_.iterations >= iterations) return;
      ++improvement_.iterations;
      // What to put back: the schedule from `from` on and the coordinator's own state.
      schedule_.stash(from);
      const TaskOrder order = order_;
      const auto plans = plans_;
      const auto put_back = [&] {
        schedule_.unstash();
        order_ = order, plans_ = plans;
        pos_ = n;
        floor_ = 0;
        next_position();
      };
      schedule_.rewind(from);
      for (int p = from; p < n; ++p) plans_[order_[p]].reset();
      pos_ = from;
      floor_ = from;
      next_position();
      if (move) {
        order_.move(last, from);
        pinned_ = true;
      } else {
        repair_.exclude(robot);
      }
      try {
        advance(plan_task, fleet, stop);
      } catch (const core::Stopped&) {
        put_back();
        return;
      }
      floor_ = 0;
      if (score() < best) {
        ++improvement_.accepted;
        kept = true;
        break;
      }
      put_back();
    }
    if (!kept) return;
  }
}

}  // namespace itplan::planner
