// The exact part of free-space construction, computed with CGAL's Boolean set
// operations (exact predicates, exact constructions) and handed back as plain
// doubles. Only src/cgal/*.cpp include CGAL; everything else sees this.
#pragma once

#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/World.hpp>

#include <array>
#include <vector>

namespace itplan::geometry::detail {

struct Segment {
  Point2 a;
  Point2 b;
};

struct PolygonWithHoles {
  Polygon outer;               // counter-clockwise
  std::vector<Polygon> holes;  // clockwise
};

using Triangle = std::array<Point2, 3>;

struct RegionGeometry {
  std::vector<Segment> allowed_boundary;   // boundary of (allowed terrain ∩ bounds)
  std::vector<Segment> obstacle_boundary;  // boundary of the union of obstacles
  std::vector<PolygonWithHoles> free;      // allowed terrain ∩ bounds minus obstacles
  std::vector<Triangle> free_triangles;    // a triangulation of `free`
  double free_area = 0.0;
};

// Computes the regions for one agent type. Polygons must have passed check_polygon.
RegionGeometry compute_region_geometry(const World& world, const AgentType& type);

}  // namespace itplan::geometry::detail
