#include <itplan/graph/NearestNeighbors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace itplan::graph {
namespace {
// Ranges this small are scanned rather than split further.
constexpr std::uint32_t kLeafSize = 8;
}  // namespace

NearestNeighbors::NearestNeighbors(const std::vector<geometry::Pose2>& poses, double heading_weight)
    : w_(heading_weight) {
  points_.reserve(poses.size());
  for (const auto& p : poses) points_.push_back(embed(p));
  order_.resize(poses.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  axis_.assign(poses.size(), 0);
  build(0, static_cast<std::uint32_t>(order_.size()), 0);
  // Store the points in tree order: a query then walks memory in the order it visits.
  std::vector<Point> in_order(points_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) in_order[i] = points_[order_[i]];
  points_ = std::move(in_order);
}

NearestNeighbors::Point NearestNeighbors::embed(const geometry::Pose2& p) const {
  return {p.x, p.y, w_ * std::cos(p.theta), w_ * std::sin(p.theta)};
}

double NearestNeighbors::distance(const geometry::Pose2& a, const geometry::Pose2& b, double heading_weight) {
  const double chord = 2.0 * heading_weight * std::sin(0.5 * geometry::angle_difference(a.theta, b.theta));
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + chord * chord);
}

// Split on the axis of largest spread at the median; the node sits at the middle.
void NearestNeighbors::build(std::uint32_t begin, std::uint32_t end, int depth) {
  if (end - begin <= kLeafSize) return;
  Point lo = points_[order_[begin]], hi = lo;
  for (std::uint32_t i = begin; i < end; ++i)
    for (int d = 0; d < 4; ++d) {
      lo[d] = std::min(lo[d], points_[order_[i]][d]);
      hi[d] = std::max(hi[d], points_[order_[i]][d]);
    }
  int axis = 0;
  for (int d = 1; d < 4; ++d)
    if (hi[d] - lo[d] > hi[axis] - lo[axis]) axis = d;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     return points_[a][axis] < points_[b][axis] || (points_[a][axis] == points_[b][axis] && a < b);
                   });
  axis_[mid] = static_cast<std::uint8_t>(axis);
  build(begin, mid, depth + 1);
  build(mid + 1, end, depth + 1);
}

std::vector<std::uint32_t> NearestNeighbors::nearest(const geometry::Pose2& query, std::size_t k, long exclude) const {
  if (k == 0 || order_.empty()) return {};
  const Point q = embed(query);
  // The best k so far, sorted by (squared distance, index); k is small, so
  // insertion into a sorted array beats a heap.
  using Entry = std::pair<double, std::uint32_t>;
  std::vector<Entry> best;
  best.reserve(k + 1);
  double worst = std::numeric_limits<double>::infinity();  // the k-th distance once full
  auto offer = [&](double d2, std::uint32_t index) {
    const Entry e{d2, index};
    if (best.size() == k && !(e < best.back())) return;
    best.insert(std::upper_bound(best.begin(), best.end(), e), e);
    if (best.size() > k) best.pop_back();
    if (best.size() == k) worst = best.back().first;
  };
  // Iterative descent with an explicit stack of ranges still to visit.
  struct Range {
    std::uint32_t begin, end;
    double bound;  // squared distance from q to the splitting plane that led here
  };
  Range stack[128];
  int top = 0;
  stack[top++] = {0, static_cast<std::uint32_t>(order_.size()), 0.0};
  auto consider = [&](std::uint32_t position) {
    const std::uint32_t index = order_[position];
    if (static_cast<long>(index) == exclude) return;
    const Point& p = points_[position];
    double d2 = 0.0;
    for (int d = 0; d < 4; ++d) d2 += (p[d] - q[d]) * (p[d] - q[d]);
    if (d2 <= worst) offer(d2, index);
  };
  while (top > 0) {
    const Range r = stack[--top];
    if (r.begin >= r.end || r.bound > worst) continue;
    if (r.end - r.begin <= kLeafSize) {  // a leaf: scan it
      for (std::uint32_t i = r.begin; i < r.end; ++i) consider(i);
      continue;
    }
    const std::uint32_t mid = r.begin + (r.end - r.begin) / 2;
    consider(mid);
    const int axis = axis_[mid];
    const double diff = q[axis] - points_[mid][axis];
    const Range left{r.begin, mid, diff > 0.0 ? diff * diff : 0.0};
    const Range right{mid + 1, r.end, diff < 0.0 ? diff * diff : 0.0};
    // The far side first onto the stack, so the near side is searched first.
    if (diff < 0.0) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  std::vector<std::uint32_t> out;
  out.reserve(best.size());
  for (const auto& e : best) out.push_back(e.second);
  return out;
}

}  // namespace itplan::graph
