#include <itplan/geometry/FootprintDistance.hpp>

#include <itplan/geometry/PolygonCheck.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace itplan::geometry {
namespace {

// A convex footprint's world vertices without allocating, counter-clockwise.
struct Corners {
  std::array<Point2, kMaxFootprintPoints> p;
  std::size_t n = 0;
};

Corners corners_of(const Footprint& f, const Pose2& pose, const Heading& h) {
  Corners c;
  const double cs = h.cos, sn = h.sin;  // once, not per vertex
  const auto place = [&](const Point2& v) {
    return Point2(pose.x + cs * v.x() - sn * v.y(), pose.y + sn * v.x() + cs * v.y());
  };
  if (const auto* b = std::get_if<BoxFootprint>(&f)) {
    const double hl = 0.5 * b->length, hw = 0.5 * b->width;
    const Point2 local[4] = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
    for (const auto& v : local) c.p[c.n++] = place(v);
  } else if (const auto* poly = std::get_if<PolygonFootprint>(&f)) {
    const bool reversed = signed_area(poly->points) < 0.0;
    const std::size_t m = std::min(poly->points.size(), kMaxFootprintPoints);
    for (std::size_t i = 0; i < m; ++i) c.p[c.n++] = place(poly->points[reversed ? m - 1 - i : i]);
  }
  return c;
}

Corners corners_of(const Footprint& f, const Pose2& pose) { return corners_of(f, pose, Heading::of(pose.theta)); }

// The largest gap between the polygons along the unit normals of a's edges
// (negative when every normal sees them overlap); a lower bound on their distance.
double widest_gap_along_edges_of(const Corners& a, const Corners& b) {
  double widest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.n; ++i) {
    const Point2 e = a.p[(i + 1) % a.n] - a.p[i];
    const double len = e.norm();
    if (len == 0.0) continue;
    const Point2 outward(e.y() / len, -e.x() / len);  // counter-clockwise polygon: right of the edge is outside
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < b.n; ++j) nearest = std::min(nearest, (b.p[j] - a.p[i]).dot(outward));
    widest = std::max(widest, nearest);
  }
  return widest;
}

// Whether p lies in the closed convex polygon.
bool contains(const Corners& c, const Point2& p) {
  for (std::size_t i = 0; i < c.n; ++i) {
    const Point2 e = c.p[(i + 1) % c.n] - c.p[i];
    const Point2 d = p - c.p[i];
    if (e.x() * d.y() - e.y() * d.x() < 0.0) return false;
  }
  return true;
}

double point_polygon_distance(const Point2& p, const Corners& c) {
  if (contains(c, p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.n; ++i) d = std::min(d, point_segment_distance(p, c.p[i], c.p[(i + 1) % c.n]));
  return d;
}

// Separating-axis test over the edge normals of `a`: whether some edge of a
// has all of b strictly outside it.
bool separated_by_edge_of(const Corners& a, const Corners& b) {
  for (std::size_t i = 0; i < a.n; ++i) {
    const Point2 e = a.p[(i + 1) % a.n] - a.p[i];
    bool all_outside = true;
    for (std::size_t j = 0; j < b.n && all_outside; ++j) {
      const Point2 d = b.p[j] - a.p[i];
      all_outside = e.x() * d.y() - e.y() * d.x() < 0.0;
    }
    if (all_outside) return true;
  }
  return false;
}

double polygon_distance(const Corners& a, const Corners& b) {
  if (!separated_by_edge_of(a, b) && !separated_by_edge_of(b, a)) return 0.0;
  // Disjoint convex polygons are nearest between a vertex of one and an edge of the other.
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.n; ++i)
    for (std::size_t j = 0; j < b.n; ++j) d = std::min(d, point_segment_distance(a.p[i], b.p[j], b.p[(j + 1) % b.n]));
  for (std::size_t j = 0; j < b.n; ++j)
    for (std::size_t i = 0; i < a.n; ++i) d = std::min(d, point_segment_distance(b.p[j], a.p[i], a.p[(i + 1) % a.n]));
  return d;
}

// Two boxes: the widest gap along the four edge normals in closed form (the
// projection of a box on a unit axis n is its centre's +- l/2 |n.u| + w/2
// |n.v|), the same value widest_gap_along_edges_of gives, without corners.
double box_gap(const BoxFootprint& a, const Pose2& pa, const Heading& ha, const BoxFootprint& b, const Pose2& pb,
               const Heading& hb) {
  const double ca = ha.cos, sa = ha.sin, cb = hb.cos, sb = hb.sin;
  const double dx = pb.x - pa.x, dy = pb.y - pa.y;
  const double al = 0.5 * a.length, aw = 0.5 * a.width, bl = 0.5 * b.length, bw = 0.5 * b.width;
  // Axes: a's (ca, sa), (-sa, ca); b's (cb, sb), (-sb, cb). cos and sin of the angle between them:
  const double c = ca * cb + sa * sb, s = ca * sb - sa * cb;
  const double ac = std::abs(c), as = std::abs(s);
  const double g1 = std::abs(dx * ca + dy * sa) - al - (bl * ac + bw * as);
  const double g2 = std::abs(-dx * sa + dy * ca) - aw - (bl * as + bw * ac);
  const double g3 = std::abs(dx * cb + dy * sb) - bl - (al * ac + aw * as);
  const double g4 = std::abs(-dx * sb + dy * cb) - bw - (al * as + aw * ac);
  return std::max(std::max(g1, g2), std::max(g3, g4));
}

// The centre of a circle footprint at a pose (circles are centred on the pose).
Point2 centre(const Pose2& pose) { return {pose.x, pose.y}; }

}  // namespace

double footprint_distance(const Footprint& a, const Pose2& pa, const Footprint& b, const Pose2& pb) {
  const auto* ca = std::get_if<CircleFootprint>(&a);
  const auto* cb = std::get_if<CircleFootprint>(&b);
  if (ca && cb) return std::max(0.0, (centre(pa) - centre(pb)).norm() - ca->radius - cb->radius);
  if (ca) return std::max(0.0, point_polygon_distance(centre(pa), corners_of(b, pb)) - ca->radius);
  if (cb) return std::max(0.0, point_polygon_distance(centre(pb), corners_of(a, pa)) - cb->radius);
  return polygon_distance(corners_of(a, pa), corners_of(b, pb));
}

double footprint_separation(const Footprint& a, const Pose2& pa, double ra, const Footprint& b, const Pose2& pb,
                            double rb, double margin) {
  const double reach = ra + rb + margin;
  const double dx = pa.x - pb.x, dy = pa.y - pb.y;
  if (dx * dx + dy * dy > reach * reach) return std::sqrt(dx * dx + dy * dy) - ra - rb;
  return footprint_separation(a, pa, Heading::of(pa.theta), ra, b, pb, Heading::of(pb.theta), rb, margin);
}

double footprint_separation(const Footprint& a, const Pose2& pa, const Heading& ha, double ra, const Footprint& b,
                            const Pose2& pb, const Heading& hb, double rb, double margin) {
  const double reach = ra + rb + margin;
  const double dx = pa.x - pb.x, dy = pa.y - pb.y;
  const double d2 = dx * dx + dy * dy;
  if (d2 > reach * reach) return std::sqrt(d2) - ra - rb;
  const auto* ca = std::get_if<CircleFootprint>(&a);
  const auto* cb = std::get_if<CircleFootprint>(&b);
  if (ca && cb) return std::sqrt(d2) - ca->radius - cb->radius;
  if (ca || cb) return footprint_distance(a, pa, b, pb);
  // Two polygons: a separating axis with room to spare settles it without the
  // full distance.
  const auto* ba = std::get_if<BoxFootprint>(&a);
  const auto* bb = std::get_if<BoxFootprint>(&b);
  if (ba && bb) {
    const double gap = box_gap(*ba, pa, ha, *bb, pb, hb);
    if (gap > margin || gap <= 0.0) return gap;
    return polygon_distance(corners_of(a, pa, ha), corners_of(b, pb, hb));
  }
  const Corners pa_corners = corners_of(a, pa, ha), pb_corners = corners_of(b, pb, hb);
  const double gap =
      std::max(widest_gap_along_edges_of(pa_corners, pb_corners), widest_gap_along_edges_of(pb_corners, pa_corners));
  if (gap > margin) return gap;
  // No separating axis: they overlap, and the least overlap over the edge
  // normals is the penetration depth (the normals of the Minkowski difference).
  if (gap <= 0.0) return gap;
  return polygon_distance(pa_corners, pb_corners);
}

bool footprints_apart(const Footprint& a, const Pose2& pa, double ra, const Footprint& b, const Pose2& pb, double rb,
                      double margin) {
  const double reach = ra + rb + margin;
  const double dx = pa.x - pb.x, dy = pa.y - pb.y;
  if (dx * dx + dy * dy > reach * reach) return true;
  return footprint_separation(a, pa, ra, b, pb, rb, margin) > margin;
}

}  // namespace itplan::geometry
