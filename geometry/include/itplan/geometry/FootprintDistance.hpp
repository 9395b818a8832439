// How far apart two robots are: the distance between their footprints (convex
// sets) at two poses, for keeping robots from touching each other.
// Not in the paper: used by the schedule (execution, Section V) to keep robots apart.
#pragma once

#include <itplan/geometry/Footprint.hpp>

namespace itplan::geometry {

// The Euclidean distance between the two footprints; 0 when they touch or overlap.
double footprint_distance(const Footprint& a, const Pose2& pa, const Footprint& b, const Pose2& pb);

// Whether the footprints are more than `margin` apart; cheap when their
// bounding circles (radii ra and rb about the poses) already say so.
bool footprints_apart(const Footprint& a, const Pose2& pa, double ra, const Footprint& b, const Pose2& pb, double rb,
                      double margin);

}  // namespace itplan::geometry
