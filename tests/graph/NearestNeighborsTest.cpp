// The PRM's nearest-neighbour index against brute force: the same k indices,
// in the same order (squared embedded distance, then index), with `exclude`
// left out, for random poses and for poses on a lattice where distances tie.
#include <itplan/graph/NearestNeighbors.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace itplan::test {
namespace {

using geometry::Pose2;

// The embedding's squared distance, computed as the index computes it.
double embedded_d2(const Pose2& a, const Pose2& b, double w) {
  const std::array<double, 4> p{a.x, a.y, w * std::cos(a.theta), w * std::sin(a.theta)};
  const std::array<double, 4> q{b.x, b.y, w * std::cos(b.theta), w * std::sin(b.theta)};
  double d2 = 0.0;
  for (int d = 0; d < 4; ++d) d2 += (p[d] - q[d]) * (p[d] - q[d]);
  return d2;
}

std::vector<std::uint32_t> brute_force(const std::vector<Pose2>& poses, const Pose2& query, std::size_t k, long exclude,
                                       double w) {
  std::vector<std::pair<double, std::uint32_t>> all;
  for (std::uint32_t i = 0; i < poses.size(); ++i)
    if (static_cast<long>(i) != exclude) all.emplace_back(embedded_d2(poses[i], query, w), i);
  std::sort(all.begin(), all.end());
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < std::min(k, all.size()); ++i) out.push_back(all[i].second);
  return out;
}

Pose2 random_pose(bool lattice) {
  if (lattice)  // few distinct values: many exact ties
    return {double(*rc::gen::inRange(0, 6)), double(*rc::gen::inRange(0, 6)),
            *rc::gen::inRange(0, 4) * std::numbers::pi / 2};
  return {*rc::gen::inRange(-100000, 100000) / 1000.0, *rc::gen::inRange(-100000, 100000) / 1000.0,
          *rc::gen::inRange(-31416, 31416) / 10000.0};
}

void expect_brute_force(bool lattice) {
  const int n = *rc::gen::inRange(0, 400);
  std::vector<Pose2> poses;
  for (int i = 0; i < n; ++i) poses.push_back(random_pose(lattice));
  const double w = *rc::gen::inRange(0, 300) / 100.0;
  const graph::NearestNeighbors index(poses, w);
  for (int q = 0; q < 10; ++q) {
    const std::size_t k = static_cast<std::size_t>(*rc::gen::inRange(0, 30));
    // A member (excluded, as the PRM asks) or a pose of its own.
    const bool member = n > 0 && *rc::gen::inRange(0, 2) == 0;
    const long exclude = member ? *rc::gen::inRange(0, n) : -1;
    const Pose2 query = member ? poses[exclude] : random_pose(lattice);
    RC_ASSERT(index.nearest(query, k, exclude) == brute_force(poses, query, k, exclude, w));
  }
}

RC_GTEST_PROP(NearestNeighbors, EqualsBruteForce, ()) { expect_brute_force(false); }
RC_GTEST_PROP(NearestNeighbors, EqualsBruteForceWhereDistancesTie, ()) { expect_brute_force(true); }

TEST(NearestNeighbors, DistanceIsTheEmbeddingsEuclideanDistance) {
  const Pose2 a{1, 2, 0.3}, b{4, -2, -2.9};
  const double w = 1.5;
  EXPECT_NEAR(graph::NearestNeighbors::distance(a, b, w), std::sqrt(embedded_d2(a, b, w)), 1e-12);
  // Turning in place by pi costs the chord of the footprint's farthest point: 2 w.
  EXPECT_NEAR(graph::NearestNeighbors::distance({0, 0, 0}, {0, 0, std::numbers::pi}, w), 2 * w, 1e-12);
}

}  // namespace
}  // namespace itplan::test
