// Pose validity by separating axes against the boundary segments near the
// footprint, plus one point-location test; see FreeSpace.hpp for the rules.
#include <itplan/Error.hpp>
#include <itplan/geometry/Footprint.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/geometry/PolygonCheck.hpp>

#include "detail/RegionGeometry.hpp"
#include "detail/SegmentGrid.hpp"

#include <boost/container/static_vector.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace itplan::geometry {
namespace {

using detail::Segment;

// At most this many cells a side: enough to keep few segments per cell in the
// worlds we plan in, small enough to build in microseconds.
constexpr int kMaxCellsPerSide = 512;

// How often the step next to a motion's end is halved where the end has
// little clearance: down to 1/256 of the resolution.
constexpr int kMotionRefinements = 8;

struct Box2 {
  double xmin, ymin, xmax, ymax;
};

double distance_to_segment(const Point2& p, const Segment& s) { return point_segment_distance(p, s.a, s.b); }

// The distance between two segments: zero when they cross, else the least
// of the four end-to-segment distances.
double segment_distance(const Segment& s, const Segment& t) {
  auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  const double d1 = cross(s.a, s.b, t.a), d2 = cross(s.a, s.b, t.b);
  const double d3 = cross(t.a, t.b, s.a), d4 = cross(t.a, t.b, s.b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0.0;
  return std::min({distance_to_segment(s.a, t), distance_to_segment(s.b, t), distance_to_segment(t.a, s),
                   distance_to_segment(t.b, s)});
}

enum class CellState : unsigned char { free, blocked, mixed };

// The footprint placed at a pose: its vertices and separating axes (polygons)
// or its centre and radius (circles).
struct PlacedFootprint {
  bool circle = false;
  Point2 centre;
  double radius = 0;
  boost::container::static_vector<Point2, kMaxFootprintPoints> vertices;  // counter-clockwise
  boost::container::static_vector<Point2, kMaxFootprintPoints> axes;      // unit edge normals

  // How deep the segment reaches into the footprint: positive when it meets the
  // interior, zero when it touches, negative when apart (by the separating gap).
  double penetration(const Segment& s) const {
    if (circle) return radius - distance_to_segment(centre, s);
    double depth = std::numeric_limits<double>::infinity();
    auto along = [&](const Point2& axis) {
      double pmin = std::numeric_limits<double>::infinity(), pmax = -pmin;
      for (const auto& v : vertices) {
        const double d = v.dot(axis);
        pmin = std::min(pmin, d);
        pmax = std::max(pmax, d);
      }
      const double sa = s.a.dot(axis), sb = s.b.dot(axis);
      // The separating-axis push-out distance; for the segment's own normal,
      // where it projects to a point, how far the footprint reaches past it.
      depth = std::min(depth, std::min(pmax - std::min(sa, sb), std::max(sa, sb) - pmin));
    };
    for (const auto& axis : axes) along(axis);
    const Point2 d = s.b - s.a;
    if (d.squaredNorm() > 0.0) along(Point2(-d.y(), d.x()).normalized());
    return depth;
  }
};

}  // namespace

struct FreeSpace::Impl {
  World world;
  AgentType type;
  std::vector<FreeRegion> regions;
  double area = 0.0;
  std::vector<detail::Triangle> triangles;
  std::vector<double> cumulative_area;

  std::vector<Segment> terrain_segments;
  std::vector<Segment> obstacle_segments;
  detail::SegmentGrid terrain_grid;
  detail::SegmentGrid obstacle_grid;
  std::vector<CellState> cell_state;
  std::vector<bool> centre_in_terrain, centre_in_obstacle;  // per cell
  std::vector<std::uint32_t> not_free_prefix;               // (columns + 1) x (rows + 1) summed-area table

  Point2 interior;
  double reach = 0.0;                  // the footprint's bounding radius
  std::vector<Point2> local_vertices;  // counter-clockwise, robot frame
  std::vector<Point2> local_axes;
  std::vector<Point2> vertex_offsets;  // per vertex: where it moves when every edge moves out by 1

  PlacedFootprint place(const Pose2& pose, double margin = 0.0) const {
    return place(pose, Eigen::Rotation2Dd(pose.theta).toRotationMatrix(), margin);
  }

  // With the rotation computed once (Eigen's Rotation2D recomputes sine and
  // cosine at every product), grown by `margin` on every side.
  PlacedFootprint place(const Pose2& pose, const Eigen::Matrix2d& r, double margin) const {
    PlacedFootprint f;
    if (const auto* c = std::get_if<CircleFootprint>(&type.footprint)) {
      f.circle = true;
      f.centre = pose.position();
      f.radius = c->radius + margin;
      return f;
    }
    for (std::size_t i = 0; i < local_vertices.size(); ++i)
      f.vertices.push_back(pose.position() + r * (local_vertices[i] + margin * vertex_offsets[i]));
    for (const auto& a : local_axes) f.axes.push_back(r * a);
    return f;
  }

  Box2 footprint_box(const Pose2& pose, const Eigen::Matrix2d& r, double margin) const {
    double hx, hy;
    if (const auto* b = std::get_if<BoxFootprint>(&type.footprint)) {
      const double hl = 0.5 * b->length + margin, hw = 0.5 * b->width + margin;
      hx = std::abs(r(0, 0)) * hl + std::abs(r(0, 1)) * hw;
      hy = std::abs(r(1, 0)) * hl + std::abs(r(1, 1)) * hw;
    } else if (const auto* c = std::get_if<CircleFootprint>(&type.footprint)) {
      hx = hy = c->radius + margin;
    } else {
      Box2 box{pose.x, pose.y, pose.x, pose.y};
      for (std::size_t i = 0; i < local_vertices.size(); ++i) {
        const Point2 p = pose.position() + r * (local_vertices[i] + margin * vertex_offsets[i]);
        box = {std::min(box.xmin, p.x()), std::min(box.ymin, p.y()), std::max(box.xmax, p.x()),
               std::max(box.ymax, p.y())};
      }
      return box;
    }
    return {pose.x - hx, pose.y - hy, pose.x + hx, pose.y + hy};
  }

  // Whether every cell of the range is free (no boundary, inside): then so is
  // whatever lies in them. O(1) by a summed-area table of the other cells.
  bool all_free(const detail::CellRange& c) const {
    const int w = terrain_grid.columns() + 1;
    const auto at = [&](int i, int j) { return not_free_prefix[j * w + i]; };
    return at(c.i1 + 1, c.j1 + 1) - at(c.i0, c.j1 + 1) - at(c.i1 + 1, c.j0) + at(c.i0, c.j0) == 0;
  }

  // Inside the allowed terrain (closed curves of its boundary) and outside
  // every obstacle, by crossing numbers over the same segments the footprint
  // test uses, so both agree on where the boundary is. Counted from the
  // centre of p's cell, whose side is known: a boundary between them crosses
  // the cell, so only the cell's own segments need testing (walking p's row
  // of cells, as a ray to the bounds would, took most of a check's time).
  bool point_free(const Point2& p) const {
    const int cell = terrain_grid.cell_of(p);
    const Point2 q = terrain_grid.cell_centre(cell);
    const Point2 d = p - q;
    // Crossings of the segment q -> p, each counted once where boundary
    // segments meet: half-open on the side of the line q -> p.
    auto crossings_odd = [&](const detail::SegmentGrid& grid, const std::vector<Segment>& segments) {
      bool odd = false;
      grid.for_each_in_cell(cell, [&](std::uint32_t s) {
        const Point2 a = segments[s].a - q, b = segments[s].b - q;
        const double va = d.x() * a.y() - d.y() * a.x(), vb = d.x() * b.y() - d.y() * b.x();
        if ((va > 0) == (vb > 0)) return;
        const Point2 e = b - a;
        const double denom = d.x() * e.y() - d.y() * e.x();
        const double t = (a.x() * e.y() - a.y() * e.x()) / denom;  // where the line q -> p meets the segment
        if (t > 0.0 && t <= 1.0) odd = !odd;
      });
      return odd;
    };
    const bool in_terrain = centre_in_terrain[cell] != crossings_odd(terrain_grid, terrain_segments);
    const bool in_obstacle = centre_in_obstacle[cell] != crossings_odd(obstacle_grid, obstacle_segments);
    return in_terrain && !in_obstacle;
  }

  // Every pose between two valid poses is valid. Between consecutive checked
  // poses no point of the footprint moves more than D, so every pose in
  // between lies within D/2 of one of them: the checked poses are grown by
  // D/2. Where an end has less clearance than that, its step is refined.
  bool motion_clear(const Pose2& from, const Pose2& to, double resolution, int refinements) const {
    const double radius = reach;
    const long steps = motion_steps(from, to, radius, resolution);
    const double travel =
        std::hypot(to.x - from.x, to.y - from.y) + std::abs(angle_difference(from.theta, to.theta)) * radius;
    const double margin = 0.5 * travel / static_cast<double>(steps);
    for (long i = 1; i < steps; ++i) {
      if (!valid(interpolate(from, to, static_cast<double>(i) / static_cast<double>(steps)), margin)) return false;
    }
    const double first = 1.0 / static_cast<double>(steps);
    for (const auto& [end, next] :
         {std::pair{from, interpolate(from, to, first)}, std::pair{to, interpolate(from, to, 1.0 - first)}}) {
      if (valid(end, margin)) continue;
      if (refinements == 0 || !motion_clear(end, next, 0.5 * resolution, refinements - 1)) return false;
    }
    return true;
  }

  // Every pose along an arc from `start` (driving `length` metres, signed,
  // steering `steer` on `radius`) is valid, as motion_clear checks a straight
  // motion: a footprint point moves at most (1 + reach / radius) metres per
  // metre driven, so checked poses grown by half that travel cover the rest.
  bool arc_clear(const Pose2& start, Steer steer, double length, double radius, double resolution,
                 int refinements) const {
    const double travel = std::abs(length) * (1.0 + reach / radius);
    const long steps = std::max(1L, static_cast<long>(std::ceil(travel / resolution)));
    const double margin = 0.5 * travel / static_cast<double>(steps);
    const auto at = [&](long i) {
      return drive(start, steer, length * static_cast<double>(i) / static_cast<double>(steps), radius);
    };
    for (long i = 1; i < steps; ++i)
      if (!valid(at(i), margin)) return false;
    const double part = length / static_cast<double>(steps);
    if (!valid(start, margin) &&
        (refinements == 0 || !arc_clear(start, steer, part, radius, 0.5 * resolution, refinements - 1)))
      return false;
    const Pose2 last = at(steps - 1);
    if (!valid(at(steps), margin) &&
        (refinements == 0 || !arc_clear(last, steer, part, radius, 0.5 * resolution, refinements - 1)))
      return false;
    return true;
  }

  // Every pose of the arc lies within the bounding radius of its circle's box.
  bool arc_sweep_free(const Pose2& start, Steer steer, double radius) const {
    const double side = steer == Steer::left ? 1.0 : -1.0;
    const Pose2 centre{start.x - side * radius * std::sin(start.theta), start.y + side * radius * std::cos(start.theta),
                       0.0};
    return sweep_free({centre.x - radius, centre.y - radius, 0.0}, {centre.x + radius, centre.y + radius, 0.0});
  }

  // Every pose of the type's curve is valid, piece by piece; straight pieces
  // as straight motions.
  bool curve_clear(const Pose2& from, const Pose2& to, double resolution) const {
    const Curve curve = motion_curve(type, from, to);
    Pose2 start = from;
    for (int i = 0; i < curve.size(); ++i) {
      const CurvePiece& piece = curve.piece(i);
      const Pose2 end = i + 1 == curve.size() ? to : drive(start, piece.steer, piece.length, curve.radius());
      if (piece.steer == Steer::straight) {
        if (!sweep_free(start, end)) {
          const auto* c = std::get_if<CircleFootprint>(&type.footprint);
          if (!valid(end)) return false;
          if (c ? !capsule_clear(start, end, c->radius) : !motion_clear(start, end, resolution, kMotionRefinements))
            return false;
        }
      } else if (!arc_sweep_free(start, piece.steer, curve.radius())) {
        if (!valid(end) || !arc_clear(start, piece.steer, piece.length, curve.radius(), resolution, kMotionRefinements))
          return false;
      }
      start = end;
    }
    return true;
  }

  // Every pose of the motion lies within the bounding radius of the segment
  // between its ends; if that box is inside the bounds and only free cells
  // meet it, every pose is valid.
  bool sweep_free(const Pose2& from, const Pose2& to) const {
    if (!std::isfinite(from.x) || !std::isfinite(from.y) || !std::isfinite(to.x) || !std::isfinite(to.y) ||
        !std::isfinite(from.theta) || !std::isfinite(to.theta))
      return false;
    const double r = reach + kContactTolerance;
    const Box2 box{std::min(from.x, to.x) - r, std::min(from.y, to.y) - r, std::max(from.x, to.x) + r,
                   std::max(from.y, to.y) + r};
    const Bounds& b = world.bounds;
    if (box.xmin < b.xmin || box.ymin < b.ymin || box.xmax > b.xmax || box.ymax > b.ymax) return false;
    return all_free(terrain_grid.cells_overlapping(box.xmin, box.ymin, box.xmax, box.ymax));
  }

  // A disc's motion sweeps a capsule (turning moves no point of it): with both
  // ends valid, the motion is valid unless the capsule reaches across a
  // terrain boundary or touches an obstacle, tested exactly against the
  // segments in the cells within the radius of the path.
  bool capsule_clear(const Pose2& from, const Pose2& to, double radius) const {
    const Segment path{from.position(), to.position()};
    const double tol = kContactTolerance;
    const double reach_out = radius + tol;
    auto blocks = [&](const detail::CellRange& cells) {
      return terrain_grid.any_in(
                 cells, [&](std::uint32_t s) { return segment_distance(path, terrain_segments[s]) < radius - tol; }) ||
             obstacle_grid.any_in(
                 cells, [&](std::uint32_t s) { return segment_distance(path, obstacle_segments[s]) <= reach_out; });
    };
    // Column by column, the rows the capsule can reach there.
    return !terrain_grid.any_column_near(path, reach_out, blocks);
  }

  // The footprint grown by `margin` on every side is valid (margin 0: the rule itself).
  bool valid(const Pose2& pose, double margin = 0.0) const {
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return false;
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(pose.theta).toRotationMatrix();
    const Box2 box = footprint_box(pose, r, margin);
    const Bounds& b = world.bounds;
    const double tol = kContactTolerance;
    if (box.xmin < b.xmin - tol || box.ymin < b.ymin - tol || box.xmax > b.xmax + tol || box.ymax > b.ymax + tol)
      return false;
    const detail::CellRange range =
        terrain_grid.cells_overlapping(box.xmin - tol, box.ymin - tol, box.xmax + tol, box.ymax + tol);
    if (all_free(range)) return true;
    const PlacedFootprint f = place(pose, r, margin);
    // The footprint is convex: if no boundary of the allowed terrain enters its
    // interior, it lies wholly on one side, which the reference point decides.
    // Segments whose bounding boxes miss the footprint's are apart from it.
    auto near = [&](const Segment& s) {
      return std::max(s.a.x(), s.b.x()) >= box.xmin - tol && std::min(s.a.x(), s.b.x()) <= box.xmax + tol &&
             std::max(s.a.y(), s.b.y()) >= box.ymin - tol && std::min(s.a.y(), s.b.y()) <= box.ymax + tol;
    };
    if (terrain_grid.any_in(range, [&](std::uint32_t s) {
          return near(terrain_segments[s]) && f.penetration(terrain_segments[s]) > tol;
        }))
      return false;
    if (obstacle_grid.any_in(range, [&](std::uint32_t s) {
          return near(obstacle_segments[s]) && f.penetration(obstacle_segments[s]) >= -tol;
        }))
      return false;
    const Point2 reference = pose.position() + r * interior;
    const int cell = terrain_grid.cell_of(reference);
    switch (cell_state[cell]) {
      case CellState::free:
        return true;
      case CellState::blocked:
        return false;
      case CellState::mixed:
        break;
    }
    return point_free(reference);
  }
};

namespace {

// CGAL's preconditions are unchecked in release builds: refuse what it cannot take.
void require_well_formed(const World& world, const AgentType& type) {
  auto fail = [&](const std::string& what) {
    throw InputError("FreeSpace for agent type '" + type.name + "': " + what);
  };
  const Bounds& b = world.bounds;
  if (!(b.xmin < b.xmax) || !(b.ymin < b.ymax) || !std::isfinite(b.width()) || !std::isfinite(b.height()))
    fail("the bounds are empty or not finite");
  auto check = [&](const Polygon& p, const std::string& name) {
    if (const auto problem = check_polygon(p)) fail(name + ": " + problem->message);
  };
  for (std::size_t i = 0; i < world.terrain.size(); ++i) {
    check(world.terrain[i].polygon, "terrain region " + std::to_string(i));
    for (const auto& h : world.terrain[i].holes) check(h, "a hole of terrain region " + std::to_string(i));
  }
  for (std::size_t i = 0; i < world.obstacles.size(); ++i)
    check(world.obstacles[i].polygon, "obstacle " + std::to_string(i));
  if (const auto* p = std::get_if<PolygonFootprint>(&type.footprint)) {
    if (p->points.size() > kMaxFootprintPoints) fail("the footprint has more than 64 points");
    if (check_polygon(p->points) || !is_convex(p->points)) fail("the footprint is not a convex polygon");
  }
  if (!(bounding_radius(type.footprint) > 0.0) || !std::isfinite(bounding_radius(type.footprint)))
    fail("the footprint has no size");
}

}  // namespace

FreeSpace::FreeSpace(const World& world, const AgentType& type) {
  require_well_formed(world, type);
  auto built = std::make_shared<Impl>();
  Impl& m = *built;
  m.world = world;
  m.type = type;

  detail::RegionGeometry g = detail::compute_region_geometry(world, type);
  m.area = g.free_area;
  for (auto& piece : g.free) m.regions.push_back({std::move(piece.outer), std::move(piece.holes)});
  m.triangles = std::move(g.free_triangles);
  double sum = 0.0;
  for (const auto& t : m.triangles) {
    sum += 0.5 * std::abs((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
    m.cumulative_area.push_back(sum);
  }
  m.terrain_segments = std::move(g.allowed_boundary);
  m.obstacle_segments = std::move(g.obstacle_boundary);

  m.interior = interior_point(type.footprint);
  m.reach = bounding_radius(type.footprint);
  m.local_vertices = world_vertices(type.footprint, Pose2{});
  for (std::size_t i = 0, n = m.local_vertices.size(); i < n; ++i) {
    const Point2 e = m.local_vertices[(i + 1) % n] - m.local_vertices[i];
    if (e.squaredNorm() == 0.0) continue;
    const Point2 axis = Point2(-e.y(), e.x()).normalized();
    const bool parallel = std::any_of(m.local_axes.begin(), m.local_axes.end(), [&](const Point2& a) {
      return std::abs(a.x() * axis.y() - a.y() * axis.x()) < 1e-12;
    });
    if (!parallel) m.local_axes.push_back(axis);
  }
  // Growing a convex polygon by d moves each edge outwards by d; a vertex moves
  // to where its two edges' offset lines meet.
  for (std::size_t i = 0, n = m.local_vertices.size(); i < n; ++i) {
    auto outward = [&](std::size_t a, std::size_t b) {
      const Point2 e = m.local_vertices[b] - m.local_vertices[a];
      return Point2(Point2(e.y(), -e.x()).normalized());
    };
    const Point2 before = outward((i + n - 1) % n, i), after = outward(i, (i + 1) % n);
    m.vertex_offsets.push_back((before + after) / (1.0 + before.dot(after)));
  }

  const Bounds& b = world.bounds;
  const double extent = std::max(b.width(), b.height());
  const double cell = std::max(2.0 * bounding_radius(type.footprint), extent / kMaxCellsPerSide);
  m.terrain_grid = detail::SegmentGrid(b, cell, m.terrain_segments);
  m.obstacle_grid = detail::SegmentGrid(b, cell, m.obstacle_segments);
  // A cell no boundary crosses lies wholly on one side of every boundary, so
  // its centre speaks for all of it.
  m.centre_in_terrain = m.terrain_grid.inside_cell_centres(m.terrain_segments);
  m.centre_in_obstacle = m.obstacle_grid.inside_cell_centres(m.obstacle_segments);
  const std::vector<bool>& in_terrain = m.centre_in_terrain;
  const std::vector<bool>& in_obstacle = m.centre_in_obstacle;
  const int cells = m.terrain_grid.columns() * m.terrain_grid.rows();
  m.cell_state.resize(cells);
  for (int c = 0; c < cells; ++c) {
    if (!m.terrain_grid.cell_empty(c) || !m.obstacle_grid.cell_empty(c))
      m.cell_state[c] = CellState::mixed;
    else
      m.cell_state[c] = in_terrain[c] && !in_obstacle[c] ? CellState::free : CellState::blocked;
  }
  const int nx = m.terrain_grid.columns(), ny = m.terrain_grid.rows();
  m.not_free_prefix.assign(static_cast<std::size_t>(nx + 1) * (ny + 1), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.not_free_prefix[(j + 1) * (nx + 1) + i + 1] =
          (m.cell_state[j * nx + i] != CellState::free) + m.not_free_prefix[j * (nx + 1) + i + 1] +
          m.not_free_prefix[(j + 1) * (nx + 1) + i] - m.not_free_prefix[j * (nx + 1) + i];
  impl_ = std::move(built);
}

const AgentType& FreeSpace::agent_type() const { return impl_->type; }
const World& FreeSpace::world() const { return impl_->world; }
double FreeSpace::area() const { return impl_->area; }
const std::vector<FreeRegion>& FreeSpace::regions() const { return impl_->regions; }

bool FreeSpace::is_valid(const Pose2& pose) const { return impl_->valid(pose); }

bool FreeSpace::is_motion_valid(const Pose2& from, const Pose2& to, double resolution) const {
  if (!impl_->type.holonomic()) {
    if (!impl_->valid(from) || !impl_->valid(to)) return false;
    return impl_->curve_clear(from, to, resolution);
  }
  if (impl_->sweep_free(from, to)) return true;
  if (!impl_->valid(from) || !impl_->valid(to)) return false;
  if (const auto* c = std::get_if<CircleFootprint>(&impl_->type.footprint))
    return impl_->capsule_clear(from, to, c->radius);
  return impl_->motion_clear(from, to, resolution, kMotionRefinements);
}

std::string FreeSpace::explain(const Pose2& pose) const {
  const Impl& m = *impl_;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return "the pose is not finite";
  if (m.valid(pose)) return {};
  const PlacedFootprint f = m.place(pose);
  const Bounds& b = m.world.bounds;
  const Box2 box = m.footprint_box(pose, Eigen::Rotation2Dd(pose.theta).toRotationMatrix(), 0.0);
  if (box.xmin < b.xmin || box.ymin < b.ymin || box.xmax > b.xmax || box.ymax > b.ymax) {
    // The box is tight for boxes and circles; for polygons check the vertices.
    const bool out =
        f.circle || std::any_of(f.vertices.begin(), f.vertices.end(), [&](const Point2& v) { return !b.contains(v); });
    if (out) return "the footprint crosses the world bounds";
  }
  const Point2 reference = pose.transform(m.interior);
  for (std::size_t i = 0; i < m.world.obstacles.size(); ++i) {
    const Polygon& poly = m.world.obstacles[i].polygon;
    bool touches = polygon_contains(poly, reference);
    for (std::size_t k = 0; k < poly.size() && !touches; ++k)
      touches = f.penetration({poly[k], poly[(k + 1) % poly.size()]}) >= -kContactTolerance;
    if (touches) return "the footprint touches obstacle " + std::to_string(i);
  }
  const std::string& kind = m.world.kind_at(reference);
  std::ostringstream allowed;
  for (std::size_t i = 0; i < m.type.terrain.size(); ++i) allowed << (i ? ", " : "") << m.type.terrain[i];
  if (!m.type.allows(kind)) {
    return "it stands on terrain '" + kind + "', where agent type '" + m.type.name +
           "' may not go (allowed: " + allowed.str() + ")";
  }
  // Look along the footprint's outline for the kind it reaches onto.
  std::vector<Point2> outline;
  if (f.circle) {
    outline = regular_polygon(f.centre, 0.999 * f.radius, 64);
  } else {
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      const Point2& a = f.vertices[k];
      const Point2& c = f.vertices[(k + 1) % f.vertices.size()];
      for (int t = 0; t < 16; ++t) {
        const Point2 p = a + (c - a) * (t / 16.0);
        outline.push_back(reference + 0.999 * (p - reference));
      }
    }
  }
  for (const auto& p : outline) {
    const std::string& other = m.world.kind_at(p);
    if (!m.type.allows(other)) {
      return "the footprint reaches onto terrain '" + other + "', where agent type '" + m.type.name +
             "' may not go (allowed: " + allowed.str() + ")";
    }
  }
  return "the footprint leaves the terrain agent type '" + m.type.name + "' may stand on (allowed: " + allowed.str() +
         ")";
}

std::optional<Point2> FreeSpace::sample_point(core::Rng& rng) const {
  const Impl& m = *impl_;
  if (m.cumulative_area.empty() || m.cumulative_area.back() <= 0.0) return std::nullopt;
  const double pick = rng.uniform01() * m.cumulative_area.back();
  const auto it = std::upper_bound(m.cumulative_area.begin(), m.cumulative_area.end(), pick);
  const auto& t = m.triangles[std::min<std::size_t>(it - m.cumulative_area.begin(), m.triangles.size() - 1)];
  double u = rng.uniform01(), v = rng.uniform01();
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  return Point2(t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]));
}

std::optional<Pose2> FreeSpace::sample_pose(core::Rng& rng) const {
  const auto p = sample_point(rng);
  if (!p) return std::nullopt;
  return Pose2{p->x(), p->y(), rng.uniform(-std::numbers::pi, std::numbers::pi)};
}

std::optional<Pose2> FreeSpace::sample_valid_pose(core::Rng& rng, int max_attempts) const {
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    const auto pose = sample_pose(rng);
    if (!pose) return std::nullopt;
    if (impl_->valid(*pose)) return pose;
  }
  return std::nullopt;
}

}  // namespace itplan::geometry
