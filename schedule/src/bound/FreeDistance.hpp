// Shortest distances inside one free region (a polygon with holes): the
// visibility graph of its corners (Lozano-Perez and Wesley 1979), for the
// makespan's lower bound. Errs only short: a segment it cannot prove blocked
// counts as clear, so a distance it gives is never more than the shortest
// way inside the closed region.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>

#include <vector>

namespace itplan::schedule {

// The distance from p to the region's boundary (its outer ring and holes).
double distance_to_boundary(const geometry::FreeRegion& region, const geometry::Point2& p);
// The distance from p to the closed region: 0 inside it.
double distance_to_region(const geometry::FreeRegion& region, const geometry::Point2& p);

class RegionDistances {
 public:
  // Regions with more corners than this are not indexed (Euclidean distance then).
  static constexpr std::size_t kMaxCorners = 1200;

  explicit RegionDistances(const geometry::FreeRegion& region);

  bool indexed() const { return indexed_; }
  // Whether nothing of the region's boundary properly crosses the segment.
  bool clear(const geometry::Point2& a, const geometry::Point2& b) const;

  // From a point of the region to every corner: the start of distance().
  struct From {
    geometry::Point2 at;
    bool indexed = false;
    std::vector<double> to_corner;
  };
  From from(const geometry::Point2& p) const;
  // The shortest way from `a` to `b`, both points of the region; their
  // straight distance when the region is not indexed.
  double distance(const From& a, const From& b) const;
  double distance(const From& a, const geometry::Point2& b) const { return distance(a, from(b)); }

 private:
  std::vector<int> cells_along(const geometry::Point2& a, const geometry::Point2& b) const;

  const geometry::FreeRegion* region_;
  bool indexed_ = false;
  std::vector<geometry::Point2> corners_;
  std::vector<std::pair<geometry::Point2, geometry::Point2>> edges_;
  // Edges by grid cell, for clear().
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> grid_;
  mutable std::vector<int> seen_;
  mutable int stamp_ = 0;
  std::vector<double> between_;  // corners x corners, row-major
};

}  // namespace itplan::schedule
