// Pose validity: itplan's FreeSpace::is_valid against the tightest loop we
// could write by hand for the same world (the limit: what a user would get
// from code that knows the world holds only convex polygons and a box
// robot). The loop buckets every convex polygon (obstacles and the lake) in a
// uniform grid by its bounding box, and per pose tests the box against the
// polygons of the cells it covers by separating axes, deduplicated by stamp.
// FreeSpace does more: any polygon, holes, terrain painted in layers, any
// convex footprint. Both must agree on every pose.
//
// Usage: itplan_bench_validity_limit [poses]   (default 400000)
// Last lines: "case NAME: itplan/loop time ratio R".
#include "Help.hpp"

#include "support/PerformanceWorlds.hpp"

#include <itplan/geometry/FreeSpace.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

using namespace itplan;
using geometry::Point2;
using geometry::Pose2;

namespace {

constexpr double kTol = geometry::kContactTolerance;

struct Convex {
  std::vector<Point2> points;
  std::vector<Point2> normals;  // unit, one per edge
  double xmin, ymin, xmax, ymax;
  bool keep_out_interior;  // terrain (the lake): touching allowed; obstacles: touching not allowed
};

class TightLoop {
 public:
  TightLoop(const geometry::World& w, double length, double width)
      : bounds_(w.bounds), hl_(length / 2), hw_(width / 2) {
    auto add = [&](const geometry::Polygon& p, bool terrain) {
      Convex c{p, {}, 1e300, 1e300, -1e300, -1e300, terrain};
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Point2 e = p[(i + 1) % p.size()] - p[i];
        c.normals.push_back(Point2(-e.y(), e.x()).normalized());
        c.xmin = std::min(c.xmin, p[i].x()), c.ymin = std::min(c.ymin, p[i].y());
        c.xmax = std::max(c.xmax, p[i].x()), c.ymax = std::max(c.ymax, p[i].y());
      }
      polygons_.push_back(c);
    };
    for (const auto& t : w.terrain) add(t.polygon, true);
    for (const auto& o : w.obstacles) add(o.polygon, false);
    cell_ = 2.5;
    nx_ = static_cast<int>(std::ceil(bounds_.width() / cell_));
    ny_ = static_cast<int>(std::ceil(bounds_.height() / cell_));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::uint32_t i = 0; i < polygons_.size(); ++i) {
      const Convex& c = polygons_[i];
      for (int y = row(c.ymin - kTol); y <= row(c.ymax + kTol); ++y)
        for (int x = col(c.xmin - kTol); x <= col(c.xmax + kTol); ++x) cells_[y * nx_ + x].push_back(i);
    }
    stamp_.assign(polygons_.size(), 0);
  }

  bool valid(const Pose2& p) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    const Point2 ax(c, s), ay(-s, c);
    Point2 v[4];
    int k = 0;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      v[k++] = Point2(p.x, p.y) + sx * hl_ * ax + sy * hw_ * ay;
    const double ex = std::abs(c) * hl_ + std::abs(s) * hw_, ey = std::abs(s) * hl_ + std::abs(c) * hw_;
    const double x0 = p.x - ex, x1 = p.x + ex, y0 = p.y - ey, y1 = p.y + ey;
    if (x0 < bounds_.xmin - kTol || y0 < bounds_.ymin - kTol || x1 > bounds_.xmax + kTol || y1 > bounds_.ymax + kTol)
      return false;
    ++query_;
    for (int y = row(y0); y <= row(y1); ++y)
      for (int x = col(x0); x <= col(x1); ++x)
        for (const std::uint32_t i : cells_[y * nx_ + x]) {
          if (stamp_[i] == query_) continue;
          stamp_[i] = query_;
          const Convex& q = polygons_[i];
          if (q.xmax < x0 - kTol || q.xmin > x1 + kTol || q.ymax < y0 - kTol || q.ymin > y1 + kTol) continue;
          const double depth = overlap(v, ax, ay, q);
          if (q.keep_out_interior ? depth > kTol : depth >= -kTol) return false;
        }
    return true;
  }

 private:
  // The least overlap of the projections over every separating axis: positive
  // when the shapes overlap, negative by the gap when apart.
  static double overlap(const Point2 (&v)[4], const Point2& ax, const Point2& ay, const Convex& q) {
    double depth = 1e300;
    auto along = [&](const Point2& axis) {
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const auto& p : v) a0 = std::min(a0, p.dot(axis)), a1 = std::max(a1, p.dot(axis));
      for (const auto& p : q.points) b0 = std::min(b0, p.dot(axis)), b1 = std::max(b1, p.dot(axis));
      depth = std::min(depth, std::min(a1 - b0, b1 - a0));
    };
    along(ax);
    along(ay);
    for (const auto& n : q.normals) along(n);
    return depth;
  }
  int col(double x) const { return std::clamp(static_cast<int>((x - bounds_.xmin) / cell_), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>((y - bounds_.ymin) / cell_), 0, ny_ - 1); }

  geometry::Bounds bounds_;
  double hl_, hw_, cell_;
  int nx_, ny_;
  std::vector<Convex> polygons_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t query_ = 0;
};

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const long n = argc > 1 ? std::atol(argv[1]) : 400000;
  if (n <= 0) {
    std::fprintf(stderr, "usage: itplan_bench_validity_limit [poses > 0]\n");
    return 2;
  }
  std::vector<std::pair<std::string, double>> cases;
  std::printf("%-10s %9s %9s %12s %12s %8s %10s\n", "world", "poses", "valid", "itplan_ns", "loop_ns", "ratio",
              "disagree");
  for (const auto& [name, obstacles] : {std::pair<std::string, int>{"open", 10}, {"cluttered", 400}}) {
    const geometry::World w = bench::performance_world(obstacles);
    const geometry::AgentType type = bench::box_robot();
    const geometry::FreeSpace space(w, type);
    TightLoop loop(w, 2.0, 1.0);
    for (const bool sampled : {false, true}) {
      // Uniform poses over the bounds, and the poses a PRM asks about: its
      // candidates drawn from the free regions.
      core::Rng rng(5);
      std::vector<Pose2> poses;
      for (long i = 0; i < n; ++i)
        poses.push_back(sampled ? *space.sample_pose(rng)
                                : Pose2{rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(-3.14159, 3.14159)});
      std::vector<char> a(n), b(n);
      double ours = 1e300, limit = 1e300;
      for (int round = 0; round < 3; ++round) {  // best of three: the machine is shared
        ours = std::min(ours, seconds([&] {
                          for (long i = 0; i < n; ++i) a[i] = space.is_valid(poses[i]);
                        }));
        limit = std::min(limit, seconds([&] {
                           for (long i = 0; i < n; ++i) b[i] = loop.valid(poses[i]);
                         }));
      }
      long valid = 0, disagree = 0;
      for (long i = 0; i < n; ++i) valid += a[i], disagree += a[i] != b[i];
      const std::string label = name + (sampled ? "_prm_candidates" : "_uniform");
      std::printf("%-26s %9ld %9ld %12.1f %12.1f %8.3f %10ld\n", label.c_str(), n, valid, 1e9 * ours / n,
                  1e9 * limit / n, ours / limit, disagree);
      cases.emplace_back(label, ours / limit);
    }
  }
  for (const auto& [name, ratio] : cases) std::printf("case %s: itplan/loop time ratio %.3f\n", name.c_str(), ratio);
  return 0;
}
