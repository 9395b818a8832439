// Where labels go on a picture so that none overlaps another, a marker, or
// the picture's edge: each label tries places around its anchor (below,
// above, right, left, then further out) and takes the first that is clear,
// else the one that overlaps least, kept inside the area.
#pragma once

#include "Canvas.hpp"

#include <string>
#include <vector>

namespace itplan::render::picture {

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double overlap(const Box& o) const;
};

struct PlacedLabel {
  geometry::Point2 at;  // the text's baseline point
  Anchor anchor = Anchor::start;
};

// Width of `text` at `size` pixels in the fonts the pictures use (DejaVu Sans, about).
double text_width(const std::string& text, double size, bool bold = false);

class LabelPlacer {
 public:
  explicit LabelPlacer(Box area) : area_(area) {}
  // Something labels must keep clear of (a marker, a glyph).
  void block(const Box& box) { taken_.push_back(box); }
  void block_circle(const geometry::Point2& centre, double radius);
  // A label of `text` near `anchor`, at least `gap` pixels from it; the place is then taken.
  PlacedLabel place(const geometry::Point2& anchor, const std::string& text, double size, double gap,
                    bool bold = false);

 private:
  Box area_;
  std::vector<Box> taken_;
};

}  // namespace itplan::render::picture
