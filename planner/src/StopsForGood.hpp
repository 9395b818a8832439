// Where robots stand for good once some break down for good (the online
// session's robot_down without an end): each broken robot stands where the
// schedule has it at its time. A robot whose way then comes within reach
// of one standing for good stands where it was just before (its way is
// blocked for good); a giver whose receiver stops before the hand-off
// stands at the dock, and a receiver whose giver does waits there. That
// repeats until nobody's way meets anyone standing for good. Everyone
// else keeps the schedule: it was clear of the others as they moved, and
// it is clear of those standing. Unlike executing the schedule's execution
// graph, a robot that was to pass later where a broken one would have been
// (not where it stands) goes on.
// Not in the paper.
#pragma once

#include <itplan/schedule/Reservations.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <vector>

namespace itplan::planner::detail {

// Per robot, from when it stands for good (infinity: it keeps the
// schedule), given `broken` (per robot, the same, for those down for good).
// Reach is the two bounding radii and the pair margin of `time_step`.
std::vector<double> stops_for_good(const schedule::Schedule& schedule, const std::vector<schedule::Mover>& movers,
                                   double time_step, std::vector<double> broken);

// Whether event `e` happens when robots stand for good from `stops`:
// before its robots stop (a hand-off is over by then).
bool happens(const schedule::ScheduleEvent& e, const std::vector<double>& stops);

}  // namespace itplan::planner::detail
