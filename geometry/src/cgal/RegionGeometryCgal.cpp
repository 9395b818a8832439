// The only translation unit with CGAL's Boolean set operations: it takes about
// half a minute to compile, so nothing else may include these headers.
#include "../detail/RegionGeometry.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>

#include <list>

namespace itplan::geometry::detail {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CPoint = Kernel::Point_2;
using CPolygon = CGAL::Polygon_2<Kernel>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using CSet = CGAL::Polygon_set_2<Kernel>;

CPolygon to_cgal(const Polygon& polygon) {
  CPolygon out;
  for (const auto& p : polygon) out.push_back(CPoint(p.x(), p.y()));
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

Polygon to_plain(const CPolygon& polygon) {
  Polygon out;
  out.reserve(polygon.size());
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    out.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  return out;
}

// The union of many polygons in one aggregated sweep: joining them one at a
// time costs the size of the union so far each time (quadratic in their count).
CSet union_of(const std::vector<CPolygonWithHoles>& polygons) {
  CSet set;
  if (!polygons.empty()) set.join(polygons.begin(), polygons.end());
  return set;
}

std::vector<CPolygonWithHoles> pieces(const CSet& set);

// A region, its holes cut out (they may split it), as polygons with holes.
void append_region(const TerrainRegion& region, std::vector<CPolygonWithHoles>& out) {
  if (region.holes.empty()) {
    out.emplace_back(to_cgal(region.polygon));
    return;
  }
  std::vector<CPolygonWithHoles> holes;
  for (const auto& hole : region.holes) holes.emplace_back(to_cgal(hole));
  CSet set(to_cgal(region.polygon));
  set.difference(union_of(holes));
  for (auto& piece : pieces(set)) out.push_back(std::move(piece));
}

std::vector<CPolygonWithHoles> pieces(const CSet& set) {
  std::vector<CPolygonWithHoles> out;
  set.polygons_with_holes(std::back_inserter(out));
  return out;
}

void append_edges(const CPolygon& polygon, std::vector<Segment>& out) {
  for (auto e = polygon.edges_begin(); e != polygon.edges_end(); ++e) {
    out.push_back({{CGAL::to_double(e->source().x()), CGAL::to_double(e->source().y())},
                   {CGAL::to_double(e->target().x()), CGAL::to_double(e->target().y())}});
  }
}

void append_boundary(const CSet& set, std::vector<Segment>& out) {
  for (const auto& piece : pieces(set)) {
    append_edges(piece.outer_boundary(), out);
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) append_edges(*h, out);
  }
}

}  // namespace

RegionGeometry compute_region_geometry(const World& world, const AgentType& type) {
  const Bounds& b = world.bounds;
  const CPolygon bounds_polygon = to_cgal({{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}});

  // Painter's order: each region overrides what lies beneath it. Consecutive
  // regions that do the same (allow, or forbid) are one union, one operation.
  CSet allowed;
  if (type.allows(world.default_terrain)) allowed.insert(bounds_polygon);
  for (std::size_t i = 0; i < world.terrain.size();) {
    const bool allows = type.allows(world.terrain[i].kind);
    std::vector<CPolygonWithHoles> run;
    for (; i < world.terrain.size() && type.allows(world.terrain[i].kind) == allows; ++i)
      append_region(world.terrain[i], run);
    if (allows)
      allowed.join(union_of(run));
    else
      allowed.difference(union_of(run));
  }
  allowed.intersection(bounds_polygon);

  std::vector<CPolygonWithHoles> obstacle_polygons;
  for (const auto& obstacle : world.obstacles) obstacle_polygons.emplace_back(to_cgal(obstacle.polygon));
  const CSet obstacles = union_of(obstacle_polygons);

  CSet free = allowed;
  free.difference(obstacles);

  RegionGeometry out;
  append_boundary(allowed, out.allowed_boundary);
  append_boundary(obstacles, out.obstacle_boundary);

  CGAL::Polygon_triangulation_decomposition_2<Kernel> triangulate;
  Kernel::FT area = 0;
  for (const auto& piece : pieces(free)) {
    PolygonWithHoles plain{to_plain(piece.outer_boundary()), {}};
    area += piece.outer_boundary().area();
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) {
      plain.holes.push_back(to_plain(*h));
      area += h->area();  // holes are clockwise: negative area
    }
    out.free.push_back(std::move(plain));

    std::list<CPolygon> triangles;
    triangulate(piece, std::back_inserter(triangles));
    for (const auto& t : triangles) {
      const Polygon v = to_plain(t);
      if (v.size() == 3) out.free_triangles.push_back({v[0], v[1], v[2]});
    }
  }
  out.free_area = CGAL::to_double(area);
  return out;
}

}  // namespace itplan::geometry::detail
