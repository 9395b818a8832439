// Regret insertion (in the spirit of regret-based auctions, Heap and
// Pagnucco 2012, and regret insertion heuristics for routing): the greedy
// pass in task order gives each task the robots that finish it soonest at
// its turn, so an early task may take the one robot a later task cannot do
// without. Instead, at each position every task still to come bids twice:
// with every robot (best), and without each of the best bid's robots in
// turn (second, the least of those). The task whose second-best dropoff is
// latest goes next: for the makespan, what it stands to lose by waiting is
// largest (ranking by second - best instead gained nothing on the fleets).
// A task with no second option (only one robot could serve it) goes first;
// ties go to the earlier task in the order. Each task's flow is
// searched once (it does not depend on where the robots are) and only
// auctioned again; a bid is kept while none of the robots it looked at has
// moved, so a position costs the bids its last task disturbed (a bid does
// not notice a hand-off place taken meanwhile). Priorities the coordinator
// gave (a task put before another) are kept.
#include <itplan/core/Numbers.hpp>
#include <itplan/planner/RegretInsertion.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::planner {

using core::kInf;

RegretInsertion::RegretInsertion(RegretOptions options, int tasks)
    : rebid_(std::move(options.rebid)),
      flows_(std::move(options.flows)),
      bids_(tasks),
      releases_(std::move(options.releases)) {
  if (flows_.empty()) flows_.resize(tasks);
  if (releases_.empty()) releases_.assign(tasks, 0.0);
  timed_ = std::any_of(releases_.begin(), releases_.end(), [](double r) { return r > 0.0; });
}

double RegretInsertion::service_regret(const Bid& bid, int t) const {
  if (!timed_) return bid.second;
  const double release = releases_[t];
  // With releases, a task with no other option is not put first for that
  // alone: put first, its robots would wait for its release, holding up
  // every task after it. It counts as if it waited one service more.
  const double second = std::isfinite(bid.second) ? bid.second : bid.best + (bid.best - release);
  return second - release;
}

TaskPlan RegretInsertion::flow_for(int task, const PlanTaskFn& plan_task, search::Fleet& fleet) {
  if (!flows_[task]) return plan_task(task, fleet);
  TaskPlan plan = *flows_[task];
  if (plan.status != Status::solved || rebid_(plan, fleet)) return plan;
  return plan_task(task, fleet);  // no robots for it now: the search says why
}

void RegretInsertion::choose_next(TaskOrder& order, int position, const CoordinatedSchedule& schedule,
                                  const PlanTaskFn& plan_task, search::Fleet& fleet,
                                  const std::function<void()>& load_fleet) {
  const int n = order.size();
  const auto still_good = [&](const Bid& bid) {
    return std::all_of(bid.robots.begin(), bid.robots.end(), [&](const auto& r) {
      return schedule.parked_at(std::get<0>(r)) == std::get<1>(r) && schedule.free_at(std::get<0>(r)) == std::get<2>(r);
    });
  };
  const auto noted = [&](Bid& bid, const TaskPlan& plan) {
    for (const auto& s : plan.subtasks)
      if (std::none_of(bid.robots.begin(), bid.robots.end(), [&](const auto& r) { return std::get<0>(r) == s.robot; }))
        bid.robots.emplace_back(s.robot, schedule.parked_at(s.robot), schedule.free_at(s.robot));
  };
  int best = -1;
  double latest = -kInf;  // the chosen task's second-best service time
  // One task that may go next goes without bidding (an online arrival
  // alone, the last task of a pass): its bids could only rank it first.
  std::vector<int> open;
  for (int p = position; p < n; ++p)
    if (order.may_go_at(order[p], position)) open.push_back(p);
  if (open.size() == 1) {
    best = open.front();
    if (const int t = order[best]; !flows_[t]) {  // searched here, as a bidder's is, and auctioned by flow_for
      load_fleet();
      flows_[t] = plan_task(t, fleet);
    }
  }
  std::vector<int> bidders;  // positions of the tasks that bid
  for (int p = best < 0 ? position : n; p < n; ++p) {
    const int t = order[p];
    if (!order.may_go_at(t, position)) continue;
    if (!flows_[t]) {
      load_fleet();
      flows_[t] = plan_task(t, fleet);
    }
    if (flows_[t]->status != Status::solved) {  // nothing to bid for: settled at once
      best = p;
      break;
    }
    if (!bids_[t] || !still_good(*bids_[t])) {
      bids_[t].reset();
      load_fleet();
      TaskPlan with_all = *flows_[t];
      if (!rebid_(with_all, fleet)) {  // no robots for it now: let its search say why
        best = p;
        break;
      }
      Bid bid{with_all.estimated_finish, kInf, {}};
      noted(bid, with_all);
      std::vector<int> tried;
      for (const auto& s : with_all.subtasks) {
        if (std::find(tried.begin(), tried.end(), s.robot) != tried.end()) continue;  // serves two of its subtasks
        tried.push_back(s.robot);
        load_fleet();
        fleet.excluded[s.robot] = 1;
        TaskPlan without = *flows_[t];
        if (rebid_(without, fleet)) {
          bid.second = std::min(bid.second, without.estimated_finish);
          noted(bid, without);
        }
      }
      bids_[t] = std::move(bid);
    }
    bidders.push_back(p);
  }
  // With releases, only the tasks released soonest compete: within the
  // shortest service any of them could get of the earliest release (put
  // first, a task released later would hold its robots until then).
  const bool settled = best >= 0;
  double horizon = kInf;
  if (timed_ && !settled) {
    double first = kInf, shortest = kInf;
    for (const int p : bidders) {
      const int t = order[p];
      first = std::min(first, releases_[t]);
      shortest = std::min(shortest, bids_[t]->best - releases_[t]);
    }
    horizon = first + shortest;
  }
  for (const int p : settled ? std::vector<int>{} : bidders) {
    const int t = order[p];
    if (timed_ && releases_[t] > horizon) continue;
    const double second = service_regret(*bids_[t], t);
    if (best < 0 || second > latest) best = p, latest = second;
  }
  if (best > position) order.move(best, position);
}

}  // namespace itplan::planner
