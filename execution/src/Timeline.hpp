// Each robot's planned timeline as the execution graph and the executor
// both see it: its trajectory, standing on to its last event when that is
// later (a giver's hand-off may outlast its trajectory), and the stretches in
// which it stands.
#pragma once

#include <itplan/schedule/Schedule.hpp>

#include <vector>

namespace itplan::execution::detail {

struct Stretch {
  double t0, t1;  // the robot stands at one pose from t0 to t1
};

struct Timeline {
  schedule::Trajectory trajectory;  // extended to the robot's last event
  std::vector<Stretch> standing;    // maximal, in time order
  double end() const { return trajectory.end_time(); }
  // The stretch that holds t strictly inside; null if none.
  const Stretch* standing_around(double t) const;
};

std::vector<Timeline> timelines_of(const schedule::Schedule& schedule);

}  // namespace itplan::execution::detail
