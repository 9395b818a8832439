// The one definition of a motion between two poses (docs/formats.md section 1):
// a straight line in (x, y) with the heading turning the short way.
// Paper: Section IV-C (the local planner joining roadmap vertices; edge weights are its durations).
#pragma once

#include <itplan/geometry/AgentType.hpp>

namespace itplan::geometry {

// The pose a fraction s in [0, 1] along the motion from `from` to `to`.
Pose2 interpolate(const Pose2& from, const Pose2& to, double s);

// max(distance / speed, |heading change| / angular_speed), in seconds.
double motion_duration(const AgentType& type, const Pose2& from, const Pose2& to);

// How many equal steps the motion is checked in so that no point of the
// footprint moves more than `resolution` metres between checked poses:
// ceil(max(distance, |heading change| * bounding radius) / resolution), at least 1.
long motion_steps(const Pose2& from, const Pose2& to, double bounding_radius, double resolution);

}  // namespace itplan::geometry
