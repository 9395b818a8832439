// A robot's motion in time: timed poses joined by straight motions
// (geometry::interpolate), traversed at constant rate; a car's curves are
// held as their steps (geometry::motion_samples); equal consecutive poses
// mean waiting. Before its first point and after its last the robot stands.
// Not in the paper: the schedule behind Section V's execution times.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <vector>

namespace itplan::schedule {

struct TimedPose {
  double t = 0.0;
  geometry::Pose2 pose;
};

class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(double t, const geometry::Pose2& pose) : points_{{t, pose}} {}
  // These points as they are (in time order, none merged): a trajectory
  // put together again from parts kept apart (Session's archived past).
  static Trajectory of_points(std::vector<TimedPose> points);

  // Moves (or waits, for an unchanged pose) to `pose`, arriving at `t` (not before the end).
  void append(double t, const geometry::Pose2& pose);
  // Appends another trajectory that starts where and when this one ends.
  void extend(const Trajectory& next);

  const std::vector<TimedPose>& points() const { return points_; }
  bool empty() const { return points_.empty(); }
  double end_time() const { return points_.back().t; }
  const geometry::Pose2& end_pose() const { return points_.back().pose; }
  // Drops the first n points (fewer than it has): the past a session moves out.
  void drop_front(std::size_t n);
  // The pose at time t.
  geometry::Pose2 at(double t) const;
  // This trajectory before `t`, ending at its pose at `t` (to stand there
  // from then on: a session's robot that stops).
  Trajectory until(double t) const;

 private:
  std::vector<TimedPose> points_;
};

}  // namespace itplan::schedule
