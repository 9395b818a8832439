// The one definition of a motion between two poses (docs/formats.md sections
// 1 and 8): for a holonomic type a straight line in (x, y) with the heading
// turning the short way; for a type with a turning radius the shortest
// Dubins or Reeds-Shepp curve (Curves.hpp).
// Paper: Section IV-C (the local planner joining roadmap vertices; edge weights are its durations).
#pragma once

#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/Curves.hpp>

#include <vector>

namespace itplan::geometry {

// The pose a fraction s in [0, 1] along the straight motion from `from` to `to`.
Pose2 interpolate(const Pose2& from, const Pose2& to, double s);

// The type's curve from `from` to `to`; only for a type with a turning radius.
Curve motion_curve(const AgentType& type, const Pose2& from, const Pose2& to);

// Holonomic: max(distance / speed, |heading change| / angular_speed).
// Along a curve, piece by piece: a straight piece length / speed, an arc
// max(length / speed, turn / angular_speed). In seconds.
double motion_duration(const AgentType& type, const Pose2& from, const Pose2& to);
double curve_duration(const AgentType& type, const Curve& curve);

// How many equal steps the straight motion is checked in so that no point of the
// footprint moves more than `resolution` metres between checked poses:
// ceil(max(distance, |heading change| * bounding radius) / resolution), at least 1.
long motion_steps(const Pose2& from, const Pose2& to, double bounding_radius, double resolution);

struct MotionSample {
  double t = 0.0;  // seconds from the motion's start
  Pose2 pose;
};

// The type's motion as poses joined by straight motions: for a holonomic type
// its two ends; along a curve one pose at least every `resolution` metres of
// the curve and at every join of its pieces, so that each straight join is
// within `resolution` of the curve and is a piece of one arc or line. The
// first is `from` at 0, the last exactly `to` at motion_duration.
std::vector<MotionSample> motion_samples(const AgentType& type, const Pose2& from, const Pose2& to, double resolution);

}  // namespace itplan::geometry
