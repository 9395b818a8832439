// Choosing the neighbour structure of the PRM: itplan's static kd-tree over
// the SE(2) embedding (x, y, w cos t, w sin t) against nanoflann's
// KDTreeSingleIndexAdaptor (leaves of 8, as ours) and CGAL's spatial searching
// (Kd_tree + Orthogonal_k_neighbor_search, 4-d Epick_d), and a brute-force
// scan, on the same poses and queries, k = 10, 10^3 to 10^6 poses: build and
// one query per pose (what a PRM layer does). "same" is the share of queries
// whose k neighbours are the brute force's (ids for ours and nanoflann,
// squared distances for CGAL, whose tree holds points, not ids).
//
// Usage: itplan_bench_knn [--quick]   (--quick: up to 10^5 poses)
// Last lines: "case knn_N_poses: itplan/nanoflann time ratio R" and
// ".../cgal ..." (R < 1: itplan is faster).
#include "Help.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/graph/NearestNeighbors.hpp>

#include <CGAL/Epick_d.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_d.h>
#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

using itplan::geometry::Pose2;

namespace {

using Kernel = CGAL::Epick_d<CGAL::Dimension_tag<4>>;
using CgalPoint = Kernel::Point_d;
using Traits = CGAL::Search_traits_d<Kernel, CGAL::Dimension_tag<4>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;

using Embedded = std::array<double, 4>;

// nanoflann's view of the embedded points.
struct Cloud {
  const std::vector<Embedded>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using Nanoflann = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 4>;

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Embedded embed(const Pose2& p, double w) { return {p.x, p.y, w * std::cos(p.theta), w * std::sin(p.theta)}; }

double d2(const Embedded& a, const Embedded& b) {
  double s = 0;
  for (int d = 0; d < 4; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  const double w = 1.118;  // a 2 m x 1 m box's bounding radius
  const std::size_t k = 10;
  std::printf("%8s %10s %10s %10s %10s %7s %7s %7s   (microseconds per query, build included)\n", "poses", "itplan",
              "nanoflann", "cgal", "brute", "same", "same", "same");
  struct Ratio {
    long n;
    double nanoflann, cgal;
  };
  std::vector<Ratio> ratios;
  std::vector<long> sizes{1000L, 10000L, 100000L};
  if (!quick) sizes.push_back(1000000L);
  sizes.push_back(-10000L);  // 10^4 poses on a lattice: distances tie, and tie-breaking shows
  for (const long size : sizes) {
    const bool lattice = size < 0;
    const long n = lattice ? -size : size;
    itplan::core::Rng rng(static_cast<std::uint64_t>(n));
    std::vector<Pose2> poses;
    const double side = 5.0 * std::sqrt(static_cast<double>(n));  // the density of a PRM layer
    for (long i = 0; i < n; ++i)
      poses.push_back(
          lattice ? Pose2{double(rng.below(40)), double(rng.below(40)), 1.5707963267948966 * double(rng.below(4))}
                  : Pose2{rng.uniform(0, side), rng.uniform(0, side), rng.uniform(-3.14, 3.14)});
    std::vector<Embedded> points;
    for (const auto& p : poses) points.push_back(embed(p, w));
    const long queries = n;
    std::vector<std::vector<std::uint32_t>> ours(queries), flann(queries);
    std::vector<std::vector<double>> cgal(queries);

    const double t_ours = seconds([&] {
      const itplan::graph::NearestNeighbors index(poses, w);
      for (long q = 0; q < queries; ++q) ours[q] = index.nearest(poses[q], k, q);
    });
    const double t_flann = seconds([&] {
      const Cloud cloud{&points};
      Nanoflann index(4, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(8));
      index.buildIndex();
      std::uint32_t ids[k + 1];
      double dist[k + 1];
      for (long q = 0; q < queries; ++q) {
        const std::size_t found = index.knnSearch(points[q].data(), k + 1, ids, dist);
        for (std::size_t j = 0; j < found; ++j)
          if (ids[j] != static_cast<std::uint32_t>(q)) flann[q].push_back(ids[j]);
        flann[q].resize(std::min(flann[q].size(), k));
      }
    });
    const double t_cgal = seconds([&] {
      std::vector<CgalPoint> cp;
      for (const auto& p : points) cp.emplace_back(p.begin(), p.end());
      Search::Tree tree(cp.begin(), cp.end());
      tree.build();
      for (long q = 0; q < queries; ++q) {
        Search search(tree, cp[q], static_cast<unsigned>(k + 1));
        bool self = false;  // the query itself, at distance 0 (duplicates of it may be too)
        for (auto it = search.begin(); it != search.end(); ++it) {
          if (it->second == 0 && !self)
            self = true;
          else
            cgal[q].push_back(it->second);
        }
        cgal[q].resize(std::min(cgal[q].size(), k));
      }
    });
    const long brute_queries = std::min(queries, 1000L);
    int same_ours = 0, same_flann = 0, same_cgal = 0;
    const double t_brute = seconds([&] {
      for (long q = 0; q < brute_queries; ++q) {
        std::vector<std::pair<double, std::uint32_t>> d;
        d.reserve(n);
        for (long i = 0; i < n; ++i)
          if (i != q) d.emplace_back(d2(points[q], points[i]), static_cast<std::uint32_t>(i));
        std::partial_sort(d.begin(), d.begin() + k, d.end());  // ties by index, as ours
        std::vector<std::uint32_t> ids;
        std::vector<double> dist;
        for (std::size_t j = 0; j < k; ++j) ids.push_back(d[j].second), dist.push_back(d[j].first);
        same_ours += ours[q] == ids;
        same_flann += flann[q] == ids;
        bool close = cgal[q].size() == k;
        for (std::size_t j = 0; j < k && close; ++j) close = std::abs(cgal[q][j] - dist[j]) <= 1e-9 * (1 + dist[j]);
        same_cgal += close;
      }
    });
    const double us = 1e6;
    const auto pct = [&](int same) { return 100.0 * same / brute_queries; };
    if (lattice) std::printf("lattice:\n");
    std::printf("%8ld %10.2f %10.2f %10.2f %10.1f %6.1f%% %6.1f%% %6.1f%%\n", n, us * t_ours / queries,
                us * t_flann / queries, us * t_cgal / queries, us * t_brute / brute_queries, pct(same_ours),
                pct(same_flann), pct(same_cgal));
    if (!lattice) ratios.push_back({n, t_ours / t_flann, t_ours / t_cgal});
  }
  for (const auto& r : ratios) std::printf("case knn_%ld_poses: itplan/nanoflann time ratio %.3f\n", r.n, r.nanoflann);
  for (const auto& r : ratios) std::printf("case knn_%ld_poses: itplan/cgal time ratio %.3f\n", r.n, r.cgal);
  return 0;
}
