// Checks that a polygon is one CGAL and the validity checks can take: finite,
// at least 3 distinct points, non-zero area, simple (exact predicates).
// Not in the paper: input checks for the scenario's polygons.
#pragma once

#include <itplan/geometry/World.hpp>

#include <optional>
#include <string>

namespace itplan::geometry {

struct PolygonProblem {
  std::string message;    // what is wrong, e.g. "edges 0-1 and 2-3 cross"
  std::size_t point = 0;  // index of the point the problem is nearest to
};

std::optional<PolygonProblem> check_polygon(const Polygon& polygon);

// Signed area (positive when counter-clockwise).
double signed_area(const Polygon& polygon);

bool is_convex(const Polygon& polygon);

}  // namespace itplan::geometry
