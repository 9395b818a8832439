// The space half of the execution graph (ExecutionGraph.hpp): from every
// robot's samples on the schedule's grid, the staircase of conflicts that
// make one robot wait for another, grouped into meetings whose order the
// executor may turn round.
#pragma once

#include <itplan/execution/ExecutionGraph.hpp>

#include <vector>

namespace itplan::execution::detail {

// `robot` may pass planned time (k - 1/2) h only once `after` has reached (l + 1/2) h.
struct Precedence {
  int robot = -1;
  long long k = 0;
  int after = -1;
  long long l = 0;
  int meeting = -1;  // the meeting it keeps the order of
};

// Where two robots pass the same place, `robot` after `after` in the plan:
// every conflict of robot's samples ka..kb (runs no more than the merge
// window apart) with after's earlier ones, which lie in la..lb.
struct Meeting {
  int robot = -1, after = -1;
  long long ka = 0, kb = 0, la = 0, lb = 0;
  // The other order: `after` waits before (la - 1/2) h until `robot` has
  // reached (kb + 1/2) h. Every conflict of the meeting is then kept apart
  // the other way round; none when `after` is in it from the start or
  // `robot` never leaves it.
  bool turnable() const;
  Precedence turned() const;
};

struct SpaceOrder {
  // Only the precedences that raise F within their meeting, by robot, then
  // the robot it waits for, then k.
  std::vector<Precedence> precedences;
  std::vector<Meeting> meetings;
};

// With a cache (ExecutionGraphCache), only the pairs with a robot whose
// trajectory changed are compared again; the order is the same.
SpaceOrder space_order(const std::vector<schedule::Trajectory>& robots, const std::vector<schedule::Mover>& movers,
                       double h, ExecutionGraphStats& stats, ExecutionGraphCache::State* cache = nullptr);

}  // namespace itplan::execution::detail
