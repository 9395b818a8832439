// Pose validity: itplan's FreeSpace (segment grid + separating axes) against
// FCL (dynamic AABB tree broad phase, box-box narrow phase) and against a plain
// loop over every obstacle edge, on the same worlds and poses. Obstacle-only
// worlds, since FCL has no notion of terrain containment.
//
// Usage: itplan_bench_validity [poses]   (default 200000)
// Last lines: "case NAME: itplan/fcl time ratio R" (R < 1: itplan is faster).
#include "Help.hpp"

#include <itplan/geometry/FreeSpace.hpp>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

using namespace itplan::geometry;
using itplan::core::Rng;

namespace {

struct Rect {
  Pose2 centre;
  double w, h;
};

Polygon corners(const Rect& r) {
  Polygon p;
  for (const auto& c : {Point2(-r.w, -r.h), Point2(r.w, -r.h), Point2(r.w, r.h), Point2(-r.w, r.h)})
    p.push_back(r.centre.transform(0.5 * c));
  return p;
}

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A plain loop over every obstacle edge: separating axes, closed contact.
bool naive_valid(const std::vector<Polygon>& obstacles, const Bounds& b, double l, double w, const Pose2& pose) {
  const Eigen::Rotation2Dd r(pose.theta);
  Point2 v[4] = {{-l / 2, -w / 2}, {l / 2, -w / 2}, {l / 2, w / 2}, {-l / 2, w / 2}};
  for (auto& p : v) {
    p = pose.position() + r * p;
    if (!b.contains(p)) return false;
  }
  const Point2 axes[2] = {r * Point2(1, 0), r * Point2(0, 1)};
  for (const auto& o : obstacles) {
    for (std::size_t i = 0; i < o.size(); ++i) {
      const Point2& a = o[i];
      const Point2& c = o[(i + 1) % o.size()];
      bool separated = false;
      const Point2 n = Point2(-(c - a).y(), (c - a).x()).normalized();
      for (const Point2& axis : {axes[0], axes[1], n}) {
        double lo = 1e300, hi = -1e300;
        for (const auto& p : v) {
          lo = std::min(lo, p.dot(axis));
          hi = std::max(hi, p.dot(axis));
        }
        const double sa = a.dot(axis), sc = c.dot(axis);
        if (std::max(sa, sc) < lo - kContactTolerance || std::min(sa, sc) > hi + kContactTolerance) {
          separated = true;
          break;
        }
      }
      if (!separated) return false;
    }
    // The footprint's centre inside the obstacle.
    bool inside = false;
    for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++) {
      if ((o[i].y() > pose.y) != (o[j].y() > pose.y) &&
          pose.x < (o[j].x() - o[i].x()) * (pose.y - o[i].y()) / (o[j].y() - o[i].y()) + o[i].x())
        inside = !inside;
    }
    if (inside) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const int poses = argc > 1 ? std::atoi(argv[1]) : 200000;
  const double length = 2.0, width = 1.0;
  std::printf("pose validity, %d random poses of a %.0f x %.0f m box in a 500 m x 500 m world\n", poses, length, width);
  std::printf("%10s %14s %14s %14s %10s\n", "obstacles", "itplan ns", "fcl ns", "loop ns", "agree");
  struct Row {
    std::string name;
    double ratio_fcl, ratio_loop;
  };
  std::vector<Row> rows;
  for (const int n : {10, 100, 1000}) {
    Rng rng(static_cast<std::uint64_t>(n));
    std::vector<Rect> rects;
    World world;
    world.bounds = {0, 0, 500, 500};
    world.default_terrain = "land";
    for (int i = 0; i < n; ++i) {
      const Rect r{{rng.uniform(10, 490), rng.uniform(10, 490), rng.uniform(-3.14, 3.14)},
                   rng.uniform(2, 10),
                   rng.uniform(2, 10)};
      rects.push_back(r);
      world.obstacles.push_back({corners(r)});
    }
    const AgentType type{"truck", {"land"}, BoxFootprint{length, width}, 1, 1};
    const FreeSpace space(world, type);

    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> shapes;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    std::vector<fcl::CollisionObjectd*> raw;
    for (const auto& r : rects) {
      shapes.push_back(std::make_shared<fcl::Boxd>(r.w, r.h, 1.0));
      fcl::Transform3d t = fcl::Transform3d::Identity();
      t.translation() << r.centre.x, r.centre.y, 0;
      t.linear() = Eigen::AngleAxisd(r.centre.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      objects.push_back(std::make_unique<fcl::CollisionObjectd>(shapes.back(), t));
      raw.push_back(objects.back().get());
    }
    fcl::DynamicAABBTreeCollisionManagerd manager;
    manager.registerObjects(raw);
    manager.setup();
    auto robot_shape = std::make_shared<fcl::Boxd>(length, width, 1.0);
    fcl::CollisionObjectd robot(robot_shape);

    std::vector<Pose2> samples;
    Rng prng(99);
    for (int i = 0; i < poses; ++i)
      samples.push_back({prng.uniform(1.2, 498.8), prng.uniform(1.2, 498.8), prng.uniform(-3.14, 3.14)});
    std::vector<char> ours(poses), theirs(poses), loop(poses);

    const double t_ours = seconds([&] {
      for (int i = 0; i < poses; ++i) ours[i] = space.is_valid(samples[i]);
    });
    const double t_fcl = seconds([&] {
      for (int i = 0; i < poses; ++i) {
        fcl::Transform3d t = fcl::Transform3d::Identity();
        t.translation() << samples[i].x, samples[i].y, 0;
        t.linear() = Eigen::AngleAxisd(samples[i].theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        robot.setTransform(t);
        robot.computeAABB();
        fcl::DefaultCollisionData<double> data;
        manager.collide(&robot, &data, fcl::DefaultCollisionFunction<double>);
        theirs[i] = !data.result.isCollision();
      }
    });
    const int loop_poses = n >= 1000 ? poses / 10 : poses;  // the loop is slow; time a tenth
    std::vector<Polygon> obstacle_polygons;
    for (const auto& ob : world.obstacles) obstacle_polygons.push_back(ob.polygon);
    const double t_loop = seconds([&] {
      for (int i = 0; i < loop_poses; ++i)
        loop[i] = naive_valid(obstacle_polygons, world.bounds, length, width, samples[i]);
    });
    int agree = 0, agree_loop = 0;
    for (int i = 0; i < poses; ++i) agree += ours[i] == theirs[i];
    for (int i = 0; i < loop_poses; ++i) agree_loop += ours[i] == loop[i];
    const double ns_ours = 1e9 * t_ours / poses, ns_fcl = 1e9 * t_fcl / poses, ns_loop = 1e9 * t_loop / loop_poses;
    std::printf("%10d %14.1f %14.1f %14.1f %9.4f%%  (loop agrees %.4f%%)\n", n, ns_ours, ns_fcl, ns_loop,
                100.0 * agree / poses, 100.0 * agree_loop / loop_poses);
    rows.push_back({"validity_" + std::to_string(n) + "_obstacles", ns_ours / ns_fcl, ns_ours / ns_loop});
  }
  for (const auto& r : rows) std::printf("case %s: itplan/loop time ratio %.3f\n", r.name.c_str(), r.ratio_loop);
  for (const auto& r : rows) std::printf("case %s: itplan/fcl time ratio %.3f\n", r.name.c_str(), r.ratio_fcl);
  return 0;
}
