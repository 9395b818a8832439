#include "detail/SegmentGrid.hpp"

#include <algorithm>
#include <cmath>

namespace itplan::geometry::detail {

SegmentGrid::SegmentGrid(const Bounds& bounds, double cell_size, const std::vector<Segment>& segments)
    : x0_(bounds.xmin), y0_(bounds.ymin), h_(cell_size) {
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / h_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / h_)));
  const int cells = nx_ * ny_;

  // Each segment goes into the cells of each column it passes, rows limited to
  // the y-span it has within that column (conservative by the tolerance).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;  // (cell, segment)
  const double pad = 1e-7;
  for (std::uint32_t s = 0; s < segments.size(); ++s) {
    any_column_near(segments[s], pad, [&](const CellRange& c) {
      for (int j = c.j0; j <= c.j1; ++j) entries.emplace_back(static_cast<std::uint32_t>(j * nx_ + c.i0), s);
      return false;
    });
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  start_.assign(cells + 1, 0);
  for (const auto& e : entries) ++start_[e.first + 1];
  for (int c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  index_.reserve(entries.size());
  for (const auto& e : entries) index_.push_back(e.second);
}

int SegmentGrid::clamp_column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0_) / h_)), 0, nx_ - 1);
}

int SegmentGrid::clamp_row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0_) / h_)), 0, ny_ - 1);
}

CellRange SegmentGrid::cells_overlapping(double xmin, double ymin, double xmax, double ymax) const {
  return {clamp_column(xmin), clamp_row(ymin), clamp_column(xmax), clamp_row(ymax)};
}

int SegmentGrid::cell_of(const Point2& p) const { return clamp_row(p.y()) * nx_ + clamp_column(p.x()); }

Point2 SegmentGrid::cell_centre(int cell) const {
  return {x0_ + (cell % nx_ + 0.5) * h_, y0_ + (cell / nx_ + 0.5) * h_};
}

bool SegmentGrid::crossing_in_cell(const Segment& s, double y, int column, double& x) const {
  if ((s.a.y() > y) == (s.b.y() > y)) return false;
  x = s.a.x() + (y - s.a.y()) / (s.b.y() - s.a.y()) * (s.b.x() - s.a.x());
  return clamp_column(x) == column;
}

std::vector<bool> SegmentGrid::inside_cell_centres(const std::vector<Segment>& segments) const {
  std::vector<bool> out(static_cast<std::size_t>(nx_) * ny_);
  std::vector<double> crossings;
  for (int j = 0; j < ny_; ++j) {
    const double y = y0_ + (j + 0.5) * h_;
    crossings.clear();
    for (int i = 0; i < nx_; ++i) {
      const int c = j * nx_ + i;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        double x;
        if (crossing_in_cell(segments[index_[k]], y, i, x)) crossings.push_back(x);
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (int i = 0; i < nx_; ++i) {
      const double x = x0_ + (i + 0.5) * h_;
      const auto right = crossings.end() - std::upper_bound(crossings.begin(), crossings.end(), x);
      out[j * nx_ + i] = (right % 2) == 1;
    }
  }
  return out;
}

}  // namespace itplan::geometry::detail
