// FCL as an independent oracle for the library's validity checks: on random
// worlds of rotated boxes and convex polygons, a pose is valid exactly when
// FCL finds the footprint (extruded to a prism) clear of every obstacle and
// of the walls around the bounds; a motion the library accepts is clear at
// every one of 256 poses along it, and one it rejects comes within its
// resolution of an obstacle somewhere (the conservatism FreeSpace.hpp
// promises, and no more). FCL links to this test alone.
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/Motion.hpp>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

namespace itplan::test {
namespace {

using geometry::Point2;
using geometry::Polygon;
using geometry::Pose2;

constexpr double kSize = 40.0;  // the world is [0, kSize]^2
// Poses this close to touching (by FCL's distance) are not compared: contact
// is where the two may round either way.
constexpr double kContactBand = 1e-4;  // well above FCL's GJK tolerance (1e-6)

double uniform(double lo, double hi) { return lo + (hi - lo) * *rc::gen::inRange(0, 1 << 20) / double(1 << 20); }

// A convex polygon: points at increasing angles on an ellipse, turned.
Polygon convex_polygon(const Point2& centre, double rx, double ry, double turn, int n) {
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back((i + uniform(0.1, 0.9)) * 2 * std::numbers::pi / n);
  Polygon p;
  const Eigen::Rotation2Dd r(turn);
  for (const double a : angles) p.push_back(centre + r * Point2(rx * std::cos(a), ry * std::sin(a)));
  return p;
}

Polygon random_obstacle() {
  const Point2 c(uniform(4, kSize - 4), uniform(4, kSize - 4));
  const Eigen::Rotation2Dd turn(uniform(-3.1, 3.1));
  if (*rc::gen::inRange(0, 2) == 0) {  // a rotated box
    const double w = uniform(0.5, 3), h = uniform(0.5, 3);
    return {c + turn * Point2(-w, -h), c + turn * Point2(w, -h), c + turn * Point2(w, h), c + turn * Point2(-w, h)};
  }
  return convex_polygon(c, uniform(0.8, 3), uniform(0.8, 3), turn.angle(), *rc::gen::inRange(3, 8));
}

geometry::Footprint random_footprint() {
  switch (*rc::gen::inRange(0, 3)) {
    case 0:
      return geometry::BoxFootprint{uniform(0.5, 3), uniform(0.3, 1.5)};
    case 1:
      return geometry::CircleFootprint{uniform(0.2, 1.2)};
    default: {
      const Polygon p =
          convex_polygon({uniform(-0.3, 0.3), 0}, uniform(0.4, 1.5), uniform(0.3, 1.0), 0, *rc::gen::inRange(3, 7));
      return geometry::PolygonFootprint{p};
    }
  }
}

// A convex polygon extruded along z from -1 to 1, as FCL's convex solid.
std::shared_ptr<fcl::CollisionGeometryd> prism(const Polygon& polygon) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const double z : {-1.0, 1.0})
    for (const auto& p : polygon) vertices->emplace_back(p.x(), p.y(), z);
  const int n = static_cast<int>(polygon.size());
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // bottom, seen from below
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);  // top
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) faces->insert(faces->end(), {4, i, (i + 1) % n, n + (i + 1) % n, n + i});
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

std::shared_ptr<fcl::CollisionGeometryd> robot_shape(const geometry::Footprint& f) {
  if (const auto* b = std::get_if<geometry::BoxFootprint>(&f))
    return std::make_shared<fcl::Boxd>(b->length, b->width, 2.0);
  if (const auto* c = std::get_if<geometry::CircleFootprint>(&f))
    return std::make_shared<fcl::Cylinderd>(c->radius, 2.0);
  return prism(std::get<geometry::PolygonFootprint>(f).points);
}

fcl::Transform3d transform(const Pose2& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() << p.x, p.y, 0;
  t.linear() = Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// The oracle's world: the obstacles and four walls outside the bounds.
struct FclWorld {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  std::unique_ptr<fcl::CollisionObjectd> robot;

  FclWorld(const geometry::World& world, const geometry::Footprint& footprint) {
    for (const auto& o : world.obstacles)
      obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(prism(o.polygon)));
    const double s = kSize, t = 10.0;
    for (const Polygon& wall :
         {Polygon{{-t, -t}, {s + t, -t}, {s + t, 0}, {-t, 0}},
          Polygon{{-t, s}, {s + t, s}, {s + t, s + t}, {-t, s + t}}, Polygon{{-t, 0}, {0, 0}, {0, s}, {-t, s}},
          Polygon{{s, 0}, {s + t, 0}, {s + t, s}, {s, s}}})
      obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(prism(wall)));
    robot = std::make_unique<fcl::CollisionObjectd>(robot_shape(footprint));
  }

  // The distance from the footprint at `pose` to the nearest obstacle or wall; 0 when they overlap.
  double clearance(const Pose2& pose) {
    robot->setTransform(transform(pose));
    robot->computeAABB();
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& o : obstacles) {
      fcl::CollisionRequestd creq;
      fcl::CollisionResultd cres;
      if (fcl::collide(robot.get(), o.get(), creq, cres) > 0) return 0.0;
      fcl::DistanceRequestd dreq;
      fcl::DistanceResultd dres;
      fcl::distance(robot.get(), o.get(), dreq, dres);
      nearest = std::min(nearest, dres.min_distance);
    }
    return nearest;
  }
};

struct RandomCase {
  geometry::World world;
  geometry::AgentType type;
};

RandomCase random_case() {
  RandomCase c;
  c.world.bounds = {0, 0, kSize, kSize};
  c.world.default_terrain = "land";
  const int n = *rc::gen::inRange(0, 9);
  for (int i = 0; i < n; ++i) c.world.obstacles.push_back({random_obstacle()});
  c.type = {"robot", {"land"}, random_footprint(), 1.0, 1.0};
  return c;
}

Pose2 random_pose() { return {uniform(-1, kSize + 1), uniform(-1, kSize + 1), uniform(-3.2, 3.2)}; }

RC_GTEST_PROP(FclOracle, PoseVerdictsAgreeWithFcl, ()) {
  const RandomCase c = random_case();
  const geometry::FreeSpace space(c.world, c.type);
  FclWorld oracle(c.world, c.type.footprint);
  int compared = 0;
  for (int i = 0; i < 60; ++i) {
    const Pose2 pose = random_pose();
    const double clearance = oracle.clearance(pose);
    if (clearance > 0 && clearance < kContactBand) continue;
    ++compared;
    RC_ASSERT(space.is_valid(pose) == (clearance > 0));
  }
  RC_TAG(compared > 50 ? "compared most" : "compared some");
}

RC_GTEST_PROP(FclOracle, MotionVerdictsAreSoundAndAtMostAResolutionConservative, ()) {
  const RandomCase c = random_case();
  const geometry::FreeSpace space(c.world, c.type);
  FclWorld oracle(c.world, c.type.footprint);
  const double resolution = 0.1;
  for (int i = 0; i < 8; ++i) {
    const Pose2 from = random_pose();
    const double reach = uniform(0.5, 8), heading = uniform(-3.2, 3.2);
    const Pose2 to{from.x + reach * std::cos(heading), from.y + reach * std::sin(heading), uniform(-3.2, 3.2)};
    double least = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 256;
    for (int k = 0; k <= kSteps; ++k)
      least = std::min(least, oracle.clearance(geometry::interpolate(from, to, double(k) / kSteps)));
    // The samples miss at most half a step of any point's travel between them.
    const double turn = std::abs(std::remainder(to.theta - from.theta, 2 * std::numbers::pi));
    const double between = (reach + geometry::bounding_radius(c.type.footprint) * turn) / kSteps / 2;
    const bool valid = space.is_motion_valid(from, to, resolution);
    if (valid)
      RC_ASSERT(least > 0.0);  // never through an obstacle
    else
      RC_ASSERT(least < resolution + between + kContactBand);  // rejected only within the resolution of one
  }
}

}  // namespace
}  // namespace itplan::test
