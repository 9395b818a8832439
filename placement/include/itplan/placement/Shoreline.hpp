// Shorelines: where one terrain kind meets another (land and water, say),
// obstacles left out, as polylines parametrised by arc length. The places
// where a hand-off template can stand with one foot on each side.
// Not in the paper: its future work (automatic placement) starts here.
#pragma once

#include <itplan/geometry/Pose2.hpp>
#include <itplan/geometry/World.hpp>

#include <string>
#include <vector>

namespace itplan::placement {

struct ShorePoint {
  geometry::Point2 point = geometry::Point2::Zero();
  geometry::Point2 normal = geometry::Point2::UnitX();  // unit, from the first kind into the second
  // The template frame there: at the point, its x axis along the normal.
  geometry::Pose2 frame() const;
};

class Shoreline {
 public:
  // `points` in order, the first kind on the left when walking along them;
  // a closed shoreline repeats no point (its last point joins its first).
  Shoreline(std::vector<geometry::Point2> points, bool closed);

  double length() const { return arc_.back(); }
  bool closed() const { return closed_; }
  const std::vector<geometry::Point2>& points() const { return points_; }
  // The point at arc length s (clamped to [0, length]) and the normal of its
  // segment, turning through the bisector within a metre of a corner.
  ShorePoint at(double s) const;
  // Arc lengths of the points between segments (a closed line's first point included).
  std::vector<double> corners() const;

 private:
  std::vector<geometry::Point2> points_;  // a closed line ends with its first point again
  std::vector<double> arc_;               // arc length at each point
  bool closed_ = false;
};

// Every shoreline between the two kinds: where a region of `from` (inside the
// bounds, obstacles cut out) shares its boundary with a region of `into`.
// Longest first, ties by their first point.
std::vector<Shoreline> extract_shorelines(const geometry::World& world, const std::string& from,
                                          const std::string& into);

}  // namespace itplan::placement
