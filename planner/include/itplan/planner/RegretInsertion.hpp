// Which task the coordinator tries next by regret (planner/src/Insertion.cpp
// says how and why): the one that stands to lose most without one of its
// best robots. Without it, tasks go in the query's order.
#pragma once

#include <itplan/planner/CoordinatedSchedule.hpp>
#include <itplan/planner/TaskOrder.hpp>

#include <optional>
#include <tuple>
#include <vector>

namespace itplan::planner {

struct RegretOptions {
  RebidFn rebid;
  // Each task's release time (empty: all 0): tasks are ranked by their
  // second-best service time (dropoff - release), so a task released late
  // does not go first only for its late dropoffs.
  std::vector<double> releases;
  // Flows searched before (by an online session's earlier replanning), by
  // task (empty: none): they are only auctioned again.
  std::vector<std::optional<TaskPlan>> flows;
};

class RegretInsertion {
 public:
  RegretInsertion(RegretOptions options, int tasks);

  // Moves the task to try next to `position`. `load_fleet` sets the fleet to
  // the schedule as it stands before each search or auction.
  void choose_next(TaskOrder& order, int position, const CoordinatedSchedule& schedule, const PlanTaskFn& plan_task,
                   search::Fleet& fleet, const std::function<void()>& load_fleet);
  // The task's flow as first searched, given robots for the fleet as it stands.
  TaskPlan flow_for(int task, const PlanTaskFn& plan_task, search::Fleet& fleet);
  // Each task's flow as first searched, where it was.
  const std::vector<std::optional<TaskPlan>>& flows() const { return flows_; }

 private:
  // A task's last bid with the robots it looked at as they were then (still
  // good while none of them has moved).
  struct Bid {
    double best = 0.0;                                             // the auction's dropoff with every robot
    double second = 0.0;                                           // the least without one of the best's robots
    std::vector<std::tuple<int, graph::VertexId, double>> robots;  // (robot, parked at, free at)
  };
  // What task t is ranked by: its second-best dropoff, or with releases its second-best service time.
  double service_regret(const Bid& bid, int t) const;

  RebidFn rebid_;
  std::vector<std::optional<TaskPlan>> flows_;
  std::vector<std::optional<Bid>> bids_;
  std::vector<double> releases_;
  bool timed_ = false;  // some task is released after 0
};

}  // namespace itplan::planner
