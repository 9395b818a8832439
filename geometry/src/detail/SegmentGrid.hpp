// A uniform grid over the bounds that buckets boundary segments by the cells
// they cross, so a validity check looks only at segments near the footprint.
#pragma once

#include "RegionGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace itplan::geometry::detail {

struct CellRange {
  int i0, j0, i1, j1;  // inclusive
};

class SegmentGrid {
 public:
  SegmentGrid() = default;
  SegmentGrid(const Bounds& bounds, double cell_size, const std::vector<Segment>& segments);

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  CellRange cells_overlapping(double xmin, double ymin, double xmax, double ymax) const;
  int cell_of(const Point2& p) const;
  Point2 cell_centre(int cell) const;

  // Point location by crossing number for the centre of every cell: whether
  // a ray from it towards +x crosses the bucketed segments an odd number of
  // times, i.e. whether it lies inside the closed curves they form. One
  // sweep per row.
  std::vector<bool> inside_cell_centres(const std::vector<Segment>& segments) const;
  bool cell_empty(int cell) const { return start_[cell] == start_[cell + 1]; }

  template <class F>
  void for_each_in_cell(int cell, F&& f) const {
    for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) f(index_[k]);
  }

  // Calls f(cells) for the cells within `reach` of the segment, one column at
  // a time (the rows the segment, grown by `reach`, spans in that column),
  // until f returns true; returns whether it did. Bucketing uses it with a
  // tolerance, a disc's motion with its radius.
  template <class F>
  bool any_column_near(const Segment& s, double reach, F&& f) const {
    const double x0 = std::min(s.a.x(), s.b.x()), x1 = std::max(s.a.x(), s.b.x());
    const double dx = s.b.x() - s.a.x();
    for (int i = clamp_column(x0 - reach), last = clamp_column(x1 + reach); i <= last; ++i) {
      const double cl = std::max(x0, column_start(i) - reach), cr = std::min(x1, column_start(i) + h_ + reach);
      double ylo, yhi;
      if (std::abs(dx) < 1e-12 || cl > cr) {
        ylo = std::min(s.a.y(), s.b.y());
        yhi = std::max(s.a.y(), s.b.y());
      } else {
        const double yl = s.a.y() + (cl - s.a.x()) / dx * (s.b.y() - s.a.y());
        const double yr = s.a.y() + (cr - s.a.x()) / dx * (s.b.y() - s.a.y());
        ylo = std::min(yl, yr);
        yhi = std::max(yl, yr);
      }
      if (f(CellRange{i, clamp_row(ylo - reach), i, clamp_row(yhi + reach)})) return true;
    }
    return false;
  }

  // Calls f(segment index) for every segment bucketed in the cells; a segment
  // crossing several cells may be reported more than once.
  template <class F>
  bool any_in(const CellRange& r, F&& f) const {
    for (int j = r.j0; j <= r.j1; ++j) {
      for (int i = r.i0; i <= r.i1; ++i) {
        const int c = j * nx_ + i;
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
          if (f(index_[k])) return true;
      }
    }
    return false;
  }

 private:
  int clamp_column(double x) const;
  double column_start(int i) const { return x0_ + i * h_; }
  // Where the segment crosses the line y = `y` counts in exactly one cell of
  // the row: the one whose x-range holds the crossing.
  bool crossing_in_cell(const Segment& s, double y, int column, double& x) const;
  int clamp_row(double y) const;

  double x0_ = 0, y0_ = 0, h_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: cell c holds index_[start_[c] .. start_[c+1])
  std::vector<std::uint32_t> index_;
};

}  // namespace itplan::geometry::detail
