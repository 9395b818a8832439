#include "FreeDistance.hpp"
#include <itplan/core/Numbers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace itplan::schedule {
namespace {

using core::kInf;
constexpr double kNear = 1e-6;

double cross(const geometry::Point2& o, const geometry::Point2& a, const geometry::Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int side(double c) { return c > 1e-9 ? 1 : c < -1e-9 ? -1 : 0; }

// Each crosses the other's line strictly: touching and overlap do not block.
bool cross_properly(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                    const geometry::Point2& d) {
  const int s1 = side(cross(a, b, c)), s2 = side(cross(a, b, d));
  const int s3 = side(cross(c, d, a)), s4 = side(cross(c, d, b));
  return s1 * s2 < 0 && s3 * s4 < 0;
}

double distance_to_ring(const geometry::Polygon& ring, const geometry::Point2& p) {
  double best = kInf;
  for (std::size_t i = 0, n = ring.size(), j = n - 1; i < n; j = i++)
    best = std::min(best, geometry::point_segment_distance(p, ring[j], ring[i]));
  return best;
}

}  // namespace

double distance_to_boundary(const geometry::FreeRegion& region, const geometry::Point2& p) {
  double d = distance_to_ring(region.outer, p);
  for (const auto& hole : region.holes) d = std::min(d, distance_to_ring(hole, p));
  return d;
}

double distance_to_region(const geometry::FreeRegion& region, const geometry::Point2& p) {
  if (!geometry::polygon_contains(region.outer, p)) return distance_to_boundary(region, p);
  for (const auto& hole : region.holes)
    if (geometry::polygon_contains(hole, p)) return distance_to_boundary(region, p);
  return 0.0;
}

RegionDistances::RegionDistances(const geometry::FreeRegion& region) : region_(&region) {
  const auto add_ring = [&](const geometry::Polygon& ring) {
    for (std::size_t i = 0, n = ring.size(), j = n - 1; i < n; j = i++) {
      corners_.push_back(ring[i]);
      edges_.push_back({ring[j], ring[i]});
    }
  };
  add_ring(region.outer);
  for (const auto& hole : region.holes) add_ring(hole);
  if (corners_.size() > kMaxCorners || corners_.empty()) return;
  indexed_ = true;

  double x1 = -kInf, y1 = -kInf;
  x0_ = y0_ = kInf;
  for (const auto& c : corners_) {
    x0_ = std::min(x0_, c.x()), y0_ = std::min(y0_, c.y());
    x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
  }
  const double span = std::max({x1 - x0_, y1 - y0_, 1e-9});
  const int per_side = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(edges_.size()))), 1, 256);
  cell_ = span / per_side;
  nx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0_) / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0_) / cell_)) + 1);
  grid_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const auto& [a, b] = edges_[e];
    const int i0 = std::clamp(static_cast<int>((std::min(a.x(), b.x()) - x0_) / cell_), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((std::max(a.x(), b.x()) - x0_) / cell_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((std::min(a.y(), b.y()) - y0_) / cell_), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((std::max(a.y(), b.y()) - y0_) / cell_), 0, ny_ - 1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) grid_[static_cast<std::size_t>(j) * nx_ + i].push_back(static_cast<int>(e));
  }
  seen_.assign(edges_.size(), 0);

  // The visibility graph's shortest ways between corners (Dijkstra from each).
  const std::size_t n = corners_.size();
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (clear(corners_[i], corners_[j])) {
        const double d = (corners_[i] - corners_[j]).norm();
        adjacent[i].push_back({static_cast<int>(j), d});
        adjacent[j].push_back({static_cast<int>(i), d});
      }
  between_.assign(n * n, kInf);
  std::vector<char> done(n);
  for (std::size_t s = 0; s < n; ++s) {
    double* row = &between_[s * n];
    std::fill(done.begin(), done.end(), 0);
    row[s] = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t u = n;
      for (std::size_t v = 0; v < n; ++v)
        if (!done[v] && row[v] < kInf && (u == n || row[v] < row[u])) u = v;
      if (u == n) break;
      done[u] = 1;
      for (const auto& [v, w] : adjacent[u]) row[v] = std::min(row[v], row[u] + w);
    }
  }
}

std::vector<int> RegionDistances::cells_along(const geometry::Point2& a, const geometry::Point2& b) const {
  std::vector<int> cells;
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(4.0 * length / cell_)));
  for (int k = 0; k <= steps; ++k) {
    const geometry::Point2 p = a + (b - a) * (static_cast<double>(k) / steps);
    const int i = std::clamp(static_cast<int>((p.x() - x0_) / cell_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((p.y() - y0_) / cell_), 0, ny_ - 1);
    // The cell and its neighbours: a segment cutting a cell's corner between two samples is still seen.
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int ii = i + di, jj = j + dj;
        if (ii < 0 || jj < 0 || ii >= nx_ || jj >= ny_) continue;
        const int c = jj * nx_ + ii;
        if (cells.empty() ||
            std::find(cells.end() - std::min<std::size_t>(cells.size(), 9), cells.end(), c) == cells.end())
          cells.push_back(c);
      }
  }
  return cells;
}

bool RegionDistances::clear(const geometry::Point2& a, const geometry::Point2& b) const {
  if (!indexed_) return true;
  ++stamp_;
  for (const int c : cells_along(a, b))
    for (const int e : grid_[c]) {
      if (seen_[e] == stamp_) continue;
      seen_[e] = stamp_;
      if (cross_properly(a, b, edges_[e].first, edges_[e].second)) return false;
    }
  // Between two corners of one hole a segment may run through the hole without
  // crossing it. On the boundary counts as inside: erring towards clear only shortens.
  return distance_to_region(*region_, 0.5 * (a + b)) <= kNear;
}

RegionDistances::From RegionDistances::from(const geometry::Point2& p) const {
  From f{p, indexed_, {}};
  if (!indexed_) return f;
  const std::size_t n = corners_.size();
  f.to_corner.assign(n, kInf);
  for (std::size_t u = 0; u < n; ++u) {
    if (!clear(p, corners_[u])) continue;
    const double d = (p - corners_[u]).norm();
    const double* row = &between_[u * n];
    for (std::size_t v = 0; v < n; ++v) f.to_corner[v] = std::min(f.to_corner[v], d + row[v]);
  }
  return f;
}

double RegionDistances::distance(const From& a, const From& b) const {
  const double straight = (a.at - b.at).norm();
  if (!a.indexed || !b.indexed || clear(a.at, b.at)) return straight;
  // The shortest way bends at corners; through any corner v it is a's way to v and v's to b.
  double best = kInf;
  for (std::size_t v = 0; v < corners_.size(); ++v) best = std::min(best, a.to_corner[v] + b.to_corner[v]);
  // Nothing found (a corner case of the tolerance): the straight distance stays a bound.
  return best < kInf ? std::max(best, straight) : straight;
}

}  // namespace itplan::schedule
