// k nearest neighbours of SE(2) poses under the distance
//   d(a, b)^2 = dx^2 + dy^2 + (2 w sin(dtheta / 2))^2,
// the Euclidean distance of the embedding (x, y, w cos theta, w sin theta):
// w (the heading weight, metres per radian) is chosen so that turning counts
// as far as the footprint's farthest point travels (its bounding radius); the
// chord 2 w sin(dtheta / 2) is within 1% of the arc w |dtheta| up to 0.5 rad.
// A static kd-tree over that embedding; ties are broken by index, so results
// do not depend on the build.
// Paper: Section IV-C (connecting each PRM sample to its nearest neighbours).
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace itplan::graph {

class NearestNeighbors {
 public:
  NearestNeighbors(const std::vector<geometry::Pose2>& poses, double heading_weight);

  // Indices of the up to k poses nearest to `query`, nearest first; `exclude`
  // (an index, or -1) is skipped.
  std::vector<std::uint32_t> nearest(const geometry::Pose2& query, std::size_t k, long exclude = -1) const;

  static double distance(const geometry::Pose2& a, const geometry::Pose2& b, double heading_weight);

 private:
  using Point = std::array<double, 4>;
  Point embed(const geometry::Pose2& p) const;
  void build(std::uint32_t begin, std::uint32_t end, int depth);

  double w_;
  std::vector<Point> points_;         // in tree order (after the build)
  std::vector<std::uint32_t> order_;  // tree order: position i holds pose order_[i]; median-split ranges
  std::vector<std::uint8_t> axis_;    // split axis of the node at each position
};

}  // namespace itplan::graph
