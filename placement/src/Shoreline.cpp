#include <itplan/Error.hpp>
#include <itplan/placement/Shoreline.hpp>

#include <itplan/geometry/FreeSpace.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace itplan::placement {
namespace {

using geometry::Point2;

constexpr double kTolerance = 1e-7;   // metres: the regions come from one exact arrangement
constexpr double kCornerRound = 1.0;  // metres along the shore over which the normal turns at a corner

struct Segment {
  Point2 a, b;
};

// Boundary edges of a kind's regions, each with the region on its left
// (outer boundaries counter-clockwise, holes clockwise).
std::vector<Segment> region_edges(const geometry::World& world, const std::string& kind) {
  geometry::AgentType probe;
  probe.name = kind;
  probe.terrain = {kind};
  const geometry::FreeSpace space(world, probe);
  std::vector<Segment> out;
  auto ring = [&](const geometry::Polygon& p) {
    for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p[i], p[(i + 1) % p.size()]});
  };
  for (const auto& r : space.regions()) {
    ring(r.outer);
    for (const auto& h : r.holes) ring(h);
  }
  return out;
}

// Buckets segments by the grid cells their bounding boxes cover.
class SegmentBuckets {
 public:
  SegmentBuckets(const std::vector<Segment>& segments, const geometry::Bounds& bounds)
      : segments_(segments), x0_(bounds.xmin), y0_(bounds.ymin) {
    // About 2 sqrt(n) cells a side (64 to 4096): a detailed coast of 10^5
    // segments then has tens, not thousands, of segments in a cell along it.
    const double side = std::clamp(2.0 * std::sqrt(static_cast<double>(segments.size())), 64.0, 4096.0);
    cell_ = std::max({bounds.xmax - bounds.xmin, bounds.ymax - bounds.ymin, 1e-6}) / side;
    for (std::size_t i = 0; i < segments.size(); ++i) visit(segments[i], [&](long key) { cells_[key].push_back(i); });
  }
  template <class F>
  void near(const Segment& s, F f) const {
    std::vector<std::size_t> found;
    visit(s, [&](long key) {
      if (const auto it = cells_.find(key); it != cells_.end())
        found.insert(found.end(), it->second.begin(), it->second.end());
    });
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    for (const auto i : found) f(segments_[i]);
  }

 private:
  template <class F>
  void visit(const Segment& s, F f) const {
    const auto cx = [&](double x) { return static_cast<long>(std::floor((x - x0_) / cell_)); };
    const auto cy = [&](double y) { return static_cast<long>(std::floor((y - y0_) / cell_)); };
    for (long i = cx(std::min(s.a.x(), s.b.x()) - kTolerance); i <= cx(std::max(s.a.x(), s.b.x()) + kTolerance); ++i)
      for (long j = cy(std::min(s.a.y(), s.b.y()) - kTolerance); j <= cy(std::max(s.a.y(), s.b.y()) + kTolerance); ++j)
        f(i * 1000003L + j);
  }
  const std::vector<Segment>& segments_;
  double x0_, y0_, cell_;
  std::unordered_map<long, std::vector<std::size_t>> cells_;
};

// The part of `s` (as a sub-segment in its direction) that `t` covers from
// the other side: collinear and running the opposite way.
bool shared_part(const Segment& s, const Segment& t, Segment& out) {
  const Point2 d = s.b - s.a;
  const double length = d.norm();
  if (length <= kTolerance) return false;
  const Point2 u = d / length;
  const auto off_line = [&](const Point2& p) {
    return std::abs(u.x() * (p.y() - s.a.y()) - u.y() * (p.x() - s.a.x()));
  };
  if (off_line(t.a) > kTolerance || off_line(t.b) > kTolerance) return false;
  if (u.dot(t.b - t.a) >= 0) return false;  // same side: not a shared boundary
  const double ta = u.dot(t.a - s.a), tb = u.dot(t.b - s.a);
  const double lo = std::max(0.0, std::min(ta, tb)), hi = std::min(length, std::max(ta, tb));
  if (hi - lo <= kTolerance) return false;
  out = {s.a + lo * u, s.a + hi * u};
  return true;
}

std::pair<long long, long long> key_of(const Point2& p) {
  return {std::llround(p.x() / kTolerance / 10), std::llround(p.y() / kTolerance / 10)};
}

}  // namespace

geometry::Pose2 ShorePoint::frame() const {
  return {point.x(), point.y(), std::atan2(normal.y(), normal.x()) + 0.0};  // + 0.0: no -0 in files
}

Shoreline::Shoreline(std::vector<Point2> points, bool closed) : points_(std::move(points)), closed_(closed) {
  if (points_.size() < 2) throw UsageError("Shoreline: at least two points are needed");
  if (closed_) points_.push_back(points_.front());
  arc_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) arc_.push_back(arc_.back() + (points_[i] - points_[i - 1]).norm());
}

ShorePoint Shoreline::at(double s) const {
  s = std::clamp(s, 0.0, length());
  std::size_t i = static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
  i = std::clamp<std::size_t>(i, 1, points_.size() - 1);
  // Skip zero-length segments so that the normal is defined.
  while (i + 1 < points_.size() && arc_[i] - arc_[i - 1] <= 0.0) ++i;
  const Point2 a = points_[i - 1], b = points_[i];
  const double span = arc_[i] - arc_[i - 1];
  const double w = span > 0 ? std::clamp((s - arc_[i - 1]) / span, 0.0, 1.0) : 0.0;
  // Near a corner the normal turns from one segment's to the next, through
  // their bisector at the corner itself, so that a template can face
  // straight out of a headland.
  const std::size_t segments = points_.size() - 1;
  auto normal_of = [&](std::size_t segment) {  // 1-based, as i
    const Point2 d = points_[segment] - points_[segment - 1];
    const double n = d.norm();
    return n > 0 ? Point2(d.y() / n, -d.x() / n) : Point2(0, 0);  // the first kind is on the left
  };
  Point2 normal = normal_of(i);
  const double round = std::min(kCornerRound, span / 2);
  const double from_start = s - arc_[i - 1], to_end = arc_[i] - s;
  if (round > 0 && from_start < round && (i > 1 || closed_)) {
    const Point2 previous = normal_of(i > 1 ? i - 1 : segments);
    normal = (1 - 0.5 * (1 - from_start / round)) * normal + 0.5 * (1 - from_start / round) * previous;
  } else if (round > 0 && to_end < round && (i < segments || closed_)) {
    const Point2 next = normal_of(i < segments ? i + 1 : 1);
    normal = (1 - 0.5 * (1 - to_end / round)) * normal + 0.5 * (1 - to_end / round) * next;
  }
  if (normal.norm() > 0)
    normal.normalize();
  else
    normal = normal_of(i);  // a spike: the segment's own
  return {a + w * (b - a), normal};
}

std::vector<double> Shoreline::corners() const {
  // A closed line's first point is a corner like the others (its last point is the same one).
  return {arc_.begin() + (closed_ ? 0 : 1), arc_.end() - 1};
}

std::vector<Shoreline> extract_shorelines(const geometry::World& world, const std::string& from,
                                          const std::string& into) {
  const std::vector<Segment> mine = region_edges(world, from);
  const std::vector<Segment> theirs = region_edges(world, into);
  const SegmentBuckets buckets(theirs, world.bounds);
  std::vector<Segment> shared;
  for (const auto& s : mine) {
    buckets.near(s, [&](const Segment& t) {
      Segment piece;
      if (shared_part(s, t, piece)) shared.push_back(piece);
    });
  }

  // Chain the pieces end to start into polylines.
  std::multimap<std::pair<long long, long long>, std::size_t> starting;
  std::vector<int> incoming(shared.size(), 0);
  for (std::size_t i = 0; i < shared.size(); ++i) starting.emplace(key_of(shared[i].a), i);
  for (const auto& s : shared) {
    const auto [lo, hi] = starting.equal_range(key_of(s.b));
    for (auto it = lo; it != hi; ++it) ++incoming[it->second];
  }
  std::vector<char> used(shared.size(), 0);
  std::vector<Shoreline> out;
  auto follow = [&](std::size_t first) {
    std::vector<Point2> points{shared[first].a};
    std::size_t at = first;
    bool closed = false;
    for (;;) {
      used[at] = 1;
      points.push_back(shared[at].b);
      const auto [lo, hi] = starting.equal_range(key_of(shared[at].b));
      std::size_t next = shared.size();
      for (auto it = lo; it != hi; ++it)
        if (!used[it->second]) next = std::min(next, it->second);
      if (next == shared.size()) {
        closed = key_of(points.back()) == key_of(points.front());
        break;
      }
      at = next;
    }
    if (closed) points.pop_back();
    if (points.size() >= 2) out.emplace_back(std::move(points), closed);
  };
  for (std::size_t i = 0; i < shared.size(); ++i)  // open lines from their ends first
    if (!used[i] && incoming[i] == 0) follow(i);
  for (std::size_t i = 0; i < shared.size(); ++i)
    if (!used[i]) follow(i);
  std::stable_sort(out.begin(), out.end(), [](const Shoreline& a, const Shoreline& b) {
    if (a.length() != b.length()) return a.length() > b.length();
    const auto& p = a.points().front();
    const auto& q = b.points().front();
    return p.x() != q.x() ? p.x() < q.x() : p.y() < q.y();
  });
  return out;
}

}  // namespace itplan::placement
