// Properties of pose validity, checked with rapidcheck against an independent
// brute-force reference and under rigid motions of the whole world.
#include "support/Worlds.hpp"

#include <itplan/geometry/Motion.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

using geometry::AgentType;
using geometry::FreeSpace;
using geometry::Point2;
using geometry::Polygon;
using geometry::Pose2;
using geometry::World;

rc::Gen<double> coordinate(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 100001), [=](int i) { return lo + (hi - lo) * i / 100000.0; });
}

rc::Gen<Pose2> pose_in(double lo, double hi) {
  return rc::gen::map(rc::gen::tuple(coordinate(lo, hi), coordinate(lo, hi), coordinate(-3.14159, 3.14159)),
                      [](const std::tuple<double, double, double>& t) {
                        return Pose2{std::get<0>(t), std::get<1>(t), std::get<2>(t)};
                      });
}

// A rectangle of the given size around a centre, rotated: never self-intersecting.
Polygon rectangle(const Pose2& centre, double w, double h) {
  Polygon p;
  for (const auto& c : {Point2(-w, -h), Point2(w, -h), Point2(w, h), Point2(-w, h)})
    p.push_back(centre.transform(0.5 * c));
  return p;
}

// A world of land with a rotated lake and a rotated obstacle near the origin.
World random_world() {
  World w;
  w.bounds = {-500, -500, 500, 500};
  w.default_terrain = "land";
  w.terrain.push_back({"water", rectangle(*pose_in(-10, 10), *coordinate(4, 20), *coordinate(4, 20)), {}});
  w.obstacles.push_back({rectangle(*pose_in(-10, 10), *coordinate(1, 8), *coordinate(1, 8))});
  return w;
}

AgentType random_type() {
  AgentType t = truck();
  switch (*rc::gen::inRange(0, 3)) {
    case 0:
      t.footprint = geometry::BoxFootprint{*coordinate(0.5, 4), *coordinate(0.5, 2)};
      break;
    case 1:
      t.footprint = geometry::CircleFootprint{*coordinate(0.3, 2)};
      break;
    default:
      t.footprint = geometry::PolygonFootprint{{{1.5, 0}, {-1, -0.8}, {-0.6, 0}, {-1, 0.8}}};
  }
  // The concave arrow above is not allowed; keep polygons convex.
  if (auto* p = std::get_if<geometry::PolygonFootprint>(&t.footprint)) p->points = {{1.5, 0}, {-1, -0.8}, {-1, 0.8}};
  return t;
}

// The footprint grown or shrunk by `d` along every side: validity of both tells
// whether a pose is within `d` of changing its verdict.
AgentType scaled(AgentType t, double d) {
  if (auto* b = std::get_if<geometry::BoxFootprint>(&t.footprint)) {
    b->length += 2 * d;
    b->width += 2 * d;
  } else if (auto* c = std::get_if<geometry::CircleFootprint>(&t.footprint)) {
    c->radius += d;
  } else {
    auto& points = std::get<geometry::PolygonFootprint>(t.footprint).points;
    for (auto& p : points) p *= 1.0 + d;
  }
  return t;
}

// Independent reference: dense points over the footprint, each checked by
// painter's order and point-in-polygon on the original world description.
bool reference_valid(const World& w, const AgentType& t, const Pose2& pose) {
  std::vector<Point2> points;
  if (const auto* c = std::get_if<geometry::CircleFootprint>(&t.footprint)) {
    for (int ring = 0; ring <= 8; ++ring)
      for (int k = 0; k < 48; ++k) {
        const double a = 2 * std::numbers::pi * k / 48, r = c->radius * ring / 8;
        points.push_back(pose.transform({r * std::cos(a), r * std::sin(a)}));
      }
  } else {
    const auto v = geometry::world_vertices(t.footprint, pose);
    // Fan from the first vertex; points over each triangle.
    for (std::size_t i = 1; i + 1 < v.size(); ++i)
      for (int a = 0; a <= 20; ++a)
        for (int b = 0; a + b <= 20; ++b)
          points.push_back(v[0] + (v[i] - v[0]) * (a / 20.0) + (v[i + 1] - v[0]) * (b / 20.0));
  }
  for (const auto& p : points) {
    if (!w.bounds.contains(p) || !t.allows(w.kind_at(p))) return false;
    for (const auto& o : w.obstacles)
      if (geometry::polygon_contains(o.polygon, p)) return false;
  }
  return true;
}

RC_GTEST_PROP(FreeSpaceProperties, AgreesWithADenseReferenceAwayFromContact, ()) {
  const World w = random_world();
  const AgentType t = random_type();
  const Pose2 pose = *pose_in(-20, 20);
  const bool grown = FreeSpace(w, scaled(t, 0.05)).is_valid(pose);
  const bool shrunk = FreeSpace(w, scaled(t, -0.05)).is_valid(pose);
  RC_PRE(grown == shrunk);  // not within 5 cm of touching something
  RC_ASSERT(FreeSpace(w, t).is_valid(pose) == reference_valid(w, t, pose));
}

RC_GTEST_PROP(FreeSpaceProperties, ValidityIsUnchangedWhenWorldAndPoseMoveTogether, ()) {
  const World w = random_world();
  const AgentType t = random_type();
  const Pose2 pose = *pose_in(-20, 20);
  const Pose2 motion = *pose_in(-100, 100);
  RC_PRE(FreeSpace(w, scaled(t, 1e-6)).is_valid(pose) == FreeSpace(w, scaled(t, -1e-6)).is_valid(pose));

  World moved = w;
  for (auto& r : moved.terrain)
    for (auto& p : r.polygon) p = motion.transform(p);
  for (auto& o : moved.obstacles)
    for (auto& p : o.polygon) p = motion.transform(p);
  RC_ASSERT(FreeSpace(w, t).is_valid(pose) == FreeSpace(moved, t).is_valid(geometry::compose(motion, pose)));
}

RC_GTEST_PROP(FreeSpaceProperties, ValidMotionHasValidEnds, ()) {
  const World w = random_world();
  const AgentType t = random_type();
  const FreeSpace f(w, t);
  const Pose2 a = *pose_in(-20, 20), b = *pose_in(-20, 20);
  if (f.is_motion_valid(a, b, 0.1)) {
    RC_ASSERT(f.is_valid(a));
    RC_ASSERT(f.is_valid(b));
    // Every pose between, whether the check stepped or took the free sweep.
    for (int i = 1; i < 32; ++i) RC_ASSERT(f.is_valid(geometry::interpolate(a, b, i / 32.0)));
  }
}

}  // namespace
}  // namespace itplan::test
