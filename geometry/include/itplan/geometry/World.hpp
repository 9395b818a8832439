// The world as the scenario describes it: bounds, terrain regions in painter's
// order, and obstacles. Plain data; FreeSpace turns it into per-type geometry.
// Paper: Section III (the environment: terrain that decides who may go where, and obstacles).
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace itplan::geometry {

using Polygon = std::vector<Point2>;  // simple, either orientation, first point not repeated

struct Bounds {
  double xmin = 0.0;
  double ymin = 0.0;
  double xmax = 1.0;
  double ymax = 1.0;

  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  bool contains(const Point2& p) const { return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax; }
};

struct TerrainRegion {
  std::string kind;
  Polygon polygon;
  std::vector<Polygon> holes;
};

struct Obstacle {
  Polygon polygon;
};

// Where a world imported from a map lies on the Earth: its coordinates are
// `crs` ("EPSG:N", or "local" for a source without one) minus `origin`.
struct Georef {
  std::string crs;
  Point2 origin{0.0, 0.0};
};

struct World {
  Bounds bounds;
  std::optional<Georef> georef;  // maps only; planning ignores it
  std::string default_terrain = "land";
  std::vector<TerrainRegion> terrain;  // the last region containing a point sets its kind
  std::vector<Obstacle> obstacles;     // impassable for every agent type

  // The terrain kind at p by painter's order (the default where no region holds p).
  const std::string& kind_at(const Point2& p) const;

  // Every kind the world mentions: the default first, then regions' kinds in order.
  std::vector<std::string> kinds() const;
};

// Point-in-polygon by crossing number; points on an edge may go either way.
bool polygon_contains(const Polygon& polygon, const Point2& p);

// The distance from p to the segment from a to b. Inline: validity checks
// call it in their innermost loops.
inline double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace itplan::geometry
