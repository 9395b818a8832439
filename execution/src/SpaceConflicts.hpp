// The space half of the execution graph (ExecutionGraph.hpp): from every
// robot's samples on the schedule's grid, the staircase of conflicts that
// make one robot wait for another.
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
};

// Only the precedences that raise F for their pair of robots, by robot,
// then the robot it waits for, then k.
std::vector<Precedence> space_precedences(const std::vector<schedule::Trajectory>& robots,
                                          const std::vector<schedule::Mover>& movers, double h,
                                          ExecutionGraphStats& stats);

}  // namespace itplan::execution::detail
