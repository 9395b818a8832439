// A robot's footprint in its own frame: a box centred on the pose, a circle, or
// a convex polygon. All checks treat it as a closed convex set.
// Paper: Section III (a robot's body in the workspace).
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <variant>
#include <vector>

namespace itplan::geometry {

// Polygon footprints have at most this many points, so checks need no allocation.
inline constexpr std::size_t kMaxFootprintPoints = 64;

struct BoxFootprint {
  double length = 1.0;  // along the heading
  double width = 1.0;
};

struct CircleFootprint {
  double radius = 0.5;
};

struct PolygonFootprint {
  std::vector<Point2> points;  // convex, robot frame, either orientation
};

using Footprint = std::variant<BoxFootprint, CircleFootprint, PolygonFootprint>;

// Largest distance from the pose origin to any point of the footprint: how far
// a point of the robot moves per radian of turning.
double bounding_radius(const Footprint& footprint);

// A point strictly inside the footprint, in the robot frame (the origin for
// boxes and circles, the vertex mean for polygons).
Point2 interior_point(const Footprint& footprint);

// The footprint's vertices at `pose`, counter-clockwise. Empty for circles.
std::vector<Point2> world_vertices(const Footprint& footprint, const Pose2& pose);

// A regular `sides`-gon whose vertices lie `radius` from `centre`,
// counter-clockwise from the +x axis: a circle's outline through it. To
// cover a circle of radius r instead, give r / cos(pi / sides).
std::vector<Point2> regular_polygon(const Point2& centre, double radius, int sides);

// The footprint's area in square metres.
double footprint_area(const Footprint& footprint);

}  // namespace itplan::geometry
