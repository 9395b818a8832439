// What every reader of a schedule derives from it, defined once: how long
// it lasts, who holds each payload when, and where the payload is at any
// time. The pictures, the viewer, the ROS bag, the CSV and Python ask here,
// so they agree, at a hand-off too.
#pragma once

#include <itplan/schedule/Schedule.hpp>

#include <vector>

namespace itplan::schedule {

// The last time anything happens: the makespan, the end of every robot's
// trajectory, the end of every event (a hand-off lasts its duration).
double horizon(const Schedule& schedule);

// A robot holding a task's payload alone: from its pickup, or the end of the
// hand-off it received the payload in, to the start of the hand-off it gives
// it in, or its dropoff. In between, during a hand-off, both robots hold it.
// Every task's, in the order of the events that end them.
struct Holding {
  int task = -1, robot = -1;
  double from = 0.0, to = 0.0;
};
std::vector<Holding> holdings(const Schedule& schedule);

// The times a reader samples a schedule at, every `step` seconds: k * step
// for k = 0, 1, ... up to `horizon` (a time within a billionth of a step
// short of it counts), then `horizon` itself unless the last one is within
// a billionth of a step of it. The ROS bag's poses and Python's arrays use it.
std::vector<double> sample_times(double horizon, double step);
// How many sample_times gives, without making them (for an estimate).
std::size_t sample_count(double horizon, double step);

// When task `task`'s first event of `kind` happens (its pickup, its
// dropoff: its delivery); -1 when the schedule has none.
double event_time(const Schedule& schedule, int task, EventKind kind);

// Where task `task`'s payload is at time t: at `start` before its pickup;
// with the robot holding it; midway between the two robots during a hand-off;
// from its dropoff on where its robot put it down.
geometry::Point2 payload_position(const Schedule& schedule, int task, double t, const geometry::Point2& start);

}  // namespace itplan::schedule
