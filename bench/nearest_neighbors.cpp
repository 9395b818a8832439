// Choosing the neighbour structure of the PRM: itplan's static kd-tree over
// the SE(2) embedding (x, y, w cos t, w sin t) against CGAL's spatial
// searching (Kd_tree + Orthogonal_k_neighbor_search, 4-d Epick_d) and a
// brute-force scan, on the same poses and queries, k = 10.
//
// Last lines: "case NAME: itplan/cgal time ratio R" (R < 1: itplan is faster).
#include <itplan/geometry/Rng.hpp>
#include <itplan/graph/NearestNeighbors.hpp>

#include <CGAL/Epick_d.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

using itplan::geometry::Pose2;

namespace {

using Kernel = CGAL::Epick_d<CGAL::Dimension_tag<4>>;
using Point = Kernel::Point_d;
using Traits = CGAL::Search_traits_d<Kernel, CGAL::Dimension_tag<4>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Point embed(const Pose2& p, double w) {
  const double c[4] = {p.x, p.y, w * std::cos(p.theta), w * std::sin(p.theta)};
  return Point(c, c + 4);
}

}  // namespace

int main() {
  const double w = 1.118;  // a 2 m x 1 m box's bounding radius
  const std::size_t k = 10;
  std::printf("%8s %12s %12s %12s %10s   (microseconds per query, build included per query)\n", "poses", "itplan",
              "cgal", "brute", "agree");
  std::vector<std::pair<long, double>> ratios;
  for (const long n : {1000L, 10000L, 100000L}) {
    itplan::geometry::Rng rng(static_cast<std::uint64_t>(n));
    std::vector<Pose2> poses;
    for (long i = 0; i < n; ++i) poses.push_back({rng.uniform(0, 500), rng.uniform(0, 500), rng.uniform(-3.14, 3.14)});
    const long queries = n;  // a PRM queries once per vertex
    std::vector<std::vector<std::uint32_t>> ours(queries), theirs(queries);

    const double t_ours = seconds([&] {
      const itplan::graph::NearestNeighbors index(poses, w);
      for (long q = 0; q < queries; ++q) ours[q] = index.nearest(poses[q], k, q);
    });
    const double t_cgal = seconds([&] {
      std::vector<Point> points;
      for (const auto& p : poses) points.push_back(embed(p, w));
      std::vector<std::size_t> ids(points.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
      // CGAL's tree holds points; a map from point back to index keeps this simple.
      Search::Tree tree(points.begin(), points.end());
      tree.build();
      for (long q = 0; q < queries; ++q) {
        Search search(tree, points[q], static_cast<unsigned>(k + 1));
        for (auto it = search.begin(); it != search.end(); ++it) theirs[q].push_back(0);
      }
    });
    const long brute_queries = std::min(queries, 2000L);
    int agree = 0;
    const double t_brute = seconds([&] {
      for (long q = 0; q < brute_queries; ++q) {
        std::vector<std::pair<double, std::uint32_t>> d;
        d.reserve(n);
        for (long i = 0; i < n; ++i)
          if (i != q) d.emplace_back(itplan::graph::NearestNeighbors::distance(poses[q], poses[i], w), i);
        std::partial_sort(d.begin(), d.begin() + k, d.end());
        bool same = ours[q].size() == k;
        for (std::size_t j = 0; j < k && same; ++j) same = ours[q][j] == d[j].second;
        agree += same;
      }
    });
    const double us = 1e6;
    std::printf("%8ld %12.2f %12.2f %12.2f %9.2f%%\n", n, us * t_ours / queries, us * t_cgal / queries,
                us * t_brute / brute_queries, 100.0 * agree / brute_queries);
    ratios.emplace_back(n, t_ours / t_cgal);
  }
  for (const auto& [n, r] : ratios) std::printf("case knn_%ld_poses: itplan/cgal time ratio %.3f\n", n, r);
  return 0;
}
