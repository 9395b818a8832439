// How far apart two robots are: the distance between their footprints (convex
// sets) at two poses, for keeping robots from touching each other.
// Not in the paper: used by the schedule (execution, Section V) to keep robots apart.
#pragma once

#include <itplan/geometry/Footprint.hpp>

#include <cmath>

namespace itplan::geometry {

// The Euclidean distance between the two footprints; 0 when they touch or overlap.
double footprint_distance(const Footprint& a, const Pose2& pa, const Footprint& b, const Pose2& pb);

// A lower bound on the distance between the footprints that is their exact
// distance whenever it is at most `margin`: the bounding circles' gap (radii
// ra and rb about the poses) or a separating axis when either clears the
// margin, else the distance. Negative when they overlap: then minus the
// value is a lower bound on the penetration depth (exact for two polygons or
// two circles; 0 for a circle in a polygon). Cheap where robots are well
// apart, and tells how far they are apart or into each other, so that a
// caller can skip the times at which that cannot change.
double footprint_separation(const Footprint& a, const Pose2& pa, double ra, const Footprint& b, const Pose2& pb,
                            double rb, double margin);

// A heading's cosine and sine, for a caller that compares one pose with many.
struct Heading {
  double cos = 1.0, sin = 0.0;
  static Heading of(double theta) { return {std::cos(theta), std::sin(theta)}; }
};

// The same, with the poses' headings given (Heading::of(pa.theta), ...).
double footprint_separation(const Footprint& a, const Pose2& pa, const Heading& ha, double ra, const Footprint& b,
                            const Pose2& pb, const Heading& hb, double rb, double margin);

// Whether the footprints are more than `margin` apart (footprint_separation > margin).
bool footprints_apart(const Footprint& a, const Pose2& pa, double ra, const Footprint& b, const Pose2& pb, double rb,
                      double margin);

}  // namespace itplan::geometry
