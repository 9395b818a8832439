// Polygon checks with exact predicates (CGAL's filtered Epick kernel).
#include <itplan/geometry/PolygonCheck.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace itplan::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = Kernel::Point_2;
using CSegment = Kernel::Segment_2;

// Finding which edges cross is quadratic; above this size we only say that some do.
constexpr std::size_t kPairSearchLimit = 2000;

}  // namespace

double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool is_convex(const Polygon& polygon) {
  std::vector<CPoint> points;
  for (const auto& p : polygon) points.emplace_back(p.x(), p.y());
  return CGAL::is_convex_2(points.begin(), points.end(), Kernel()) &&
         CGAL::is_simple_2(points.begin(), points.end(), Kernel());
}

std::optional<PolygonProblem> check_polygon(const Polygon& polygon) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (!std::isfinite(polygon[i].x()) || !std::isfinite(polygon[i].y()))
      return PolygonProblem{"point is not finite", i};
  }
  std::set<std::pair<double, double>> distinct;
  for (const auto& p : polygon) distinct.emplace(p.x(), p.y());
  if (distinct.size() < 3) {
    return PolygonProblem{"a polygon needs at least 3 distinct points, found " + std::to_string(distinct.size()), 0};
  }
  std::vector<CPoint> points;
  points.reserve(polygon.size());
  for (const auto& p : polygon) points.emplace_back(p.x(), p.y());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i] == points[(i + 1) % points.size()])
      return PolygonProblem{"points " + std::to_string(i) + " and " + std::to_string((i + 1) % points.size()) +
                                " are equal (an edge of zero length)",
                            (i + 1) % points.size()};
  }
  const bool collinear = std::all_of(points.begin() + 2, points.end(),
                                     [&](const CPoint& p) { return CGAL::collinear(points[0], points[1], p); });
  if (collinear) return PolygonProblem{"the polygon has zero area: all its points lie on one line", 0};
  if (CGAL::is_simple_2(points.begin(), points.end(), Kernel())) return std::nullopt;

  const std::size_t n = points.size();
  if (n <= kPairSearchLimit) {
    for (std::size_t i = 0; i < n; ++i) {
      const CSegment ei(points[i], points[(i + 1) % n]);
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
        const CSegment ej(points[j], points[(j + 1) % n]);
        if (adjacent) {
          // Adjacent edges share one point; they overlap if they fold back.
          const CPoint& shared = j == i + 1 ? points[j] : points[i];
          const CPoint& far_i = j == i + 1 ? points[i] : points[(i + 1) % n];
          const CPoint& far_j = j == i + 1 ? points[(j + 1) % n] : points[j];
          if (CGAL::collinear(far_i, shared, far_j) &&
              !CGAL::collinear_are_strictly_ordered_along_line(far_i, shared, far_j)) {
            return PolygonProblem{
                "edges " + std::to_string(i) + " and " + std::to_string(j) + " fold back on each other", j};
          }
          continue;
        }
        if (CGAL::do_intersect(ei, ej)) {
          return PolygonProblem{"the polygon is not simple: edge " + std::to_string(i) + "-" +
                                    std::to_string((i + 1) % n) + " meets edge " + std::to_string(j) + "-" +
                                    std::to_string((j + 1) % n),
                                j};
        }
      }
    }
  }
  return PolygonProblem{"the polygon is not simple (its edges cross)", 0};
}

}  // namespace itplan::geometry
