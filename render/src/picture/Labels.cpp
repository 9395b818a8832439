#include "Labels.hpp"

#include <algorithm>
#include <limits>

namespace itplan::render::picture {

double Box::overlap(const Box& o) const {
  const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
  const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
  return w > 0 && h > 0 ? w * h : 0.0;
}

double text_width(const std::string& text, double size, bool bold) {
  // Count characters, not UTF-8 bytes: continuation bytes add nothing.
  double chars = 0;
  for (const char c : text) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return chars * size * (bold ? 0.66 : 0.6);
}

void LabelPlacer::block_circle(const geometry::Point2& c, double r) {
  taken_.push_back({c.x() - r, c.y() - r, c.x() + r, c.y() + r});
}

PlacedLabel LabelPlacer::place(const geometry::Point2& a, const std::string& text, double size, double gap, bool bold) {
  const double w = text_width(text, size, bold), h = size;
  // Each label is tested against every earlier one: past this many, labels go
  // straight below their anchors, so that a map of thousands stays quick to draw.
  constexpr std::size_t kMaxPlaced = 3000;
  if (taken_.size() >= kMaxPlaced) return {{a.x(), a.y() + gap + 0.8 * h}, Anchor::middle};
  struct Candidate {
    double dx, dy;  // the box's centre from the anchor, in units of (w/2 + gap, h/2 + gap)
  };
  static const Candidate kAround[] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  double best_cost = std::numeric_limits<double>::infinity();
  Box best{};
  for (const double reach : {1.0, 2.2, 3.6}) {
    for (const auto& c : kAround) {
      const double cx = a.x() + c.dx * (w / 2 + gap * reach);
      const double cy = a.y() + c.dy * (h / 2 + gap * reach);
      Box b{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
      // Inside the area: shifted in, never cut.
      const double sx = std::max(area_.x0 - b.x0, 0.0) - std::max(b.x1 - area_.x1, 0.0);
      const double sy = std::max(area_.y0 - b.y0, 0.0) - std::max(b.y1 - area_.y1, 0.0);
      b = {b.x0 + sx, b.y0 + sy, b.x1 + sx, b.y1 + sy};
      double cost = 0;
      for (const auto& t : taken_) cost += b.overlap(t);
      cost += 0.01 * (reach - 1.0);  // nearer wins a tie
      if (cost < best_cost) best_cost = cost, best = b;
      if (cost < 1e-6) break;
    }
    if (best_cost < 0.5) break;
  }
  taken_.push_back(best);
  // Baseline of text centred in its box (the descent is about a fifth of the size).
  return {{0.5 * (best.x0 + best.x1), best.y1 - 0.2 * h}, Anchor::middle};
}

}  // namespace itplan::render::picture
