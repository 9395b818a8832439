// The PNG backend: cairo's image surface, written to memory.
#include "Canvas.hpp"

#include <itplan/Error.hpp>

#include <cairo.h>

#include <stdexcept>

namespace itplan::render::picture {

struct PngCanvas::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
};

PngCanvas::PngCanvas(double width, double height) : impl_(new Impl) {
  impl_->surface =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width + 0.5), static_cast<int>(height + 0.5));
  impl_->cr = cairo_create(impl_->surface);
  if (cairo_status(impl_->cr) != CAIRO_STATUS_SUCCESS) {
    cairo_destroy(impl_->cr);
    cairo_surface_destroy(impl_->surface);
    delete impl_;
    throw OutputError("cairo cannot make a picture of that size");
  }
  cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
  cairo_select_font_face(impl_->cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

PngCanvas::~PngCanvas() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
  delete impl_;
}

void PngCanvas::begin(const std::string&, const std::string&) {}
void PngCanvas::end() {}

void PngCanvas::paint(const Style& s) {
  cairo_t* cr = impl_->cr;
  if (s.fill) {
    cairo_set_source_rgba(cr, s.fill->r, s.fill->g, s.fill->b, s.opacity);
    if (s.stroke)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (s.stroke) {
    cairo_set_source_rgba(cr, s.stroke->r, s.stroke->g, s.stroke->b, s.opacity);
    cairo_set_line_width(cr, s.width);
    const double dashes[2] = {4 * s.width, 3 * s.width};
    cairo_set_dash(cr, dashes, s.dashed ? 2 : 0, 0);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void PngCanvas::polygon(const std::vector<Ring>& rings, const Style& style) {
  cairo_t* cr = impl_->cr;
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (const auto& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      if (i == 0)
        cairo_move_to(cr, ring[i].x(), ring[i].y());
      else
        cairo_line_to(cr, ring[i].x(), ring[i].y());
    }
    cairo_close_path(cr);
  }
  paint(style);
}

void PngCanvas::polyline(const Ring& pts, const Style& style) {
  cairo_t* cr = impl_->cr;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, pts[i].x(), pts[i].y());
    else
      cairo_line_to(cr, pts[i].x(), pts[i].y());
  }
  Style s = style;
  s.fill.reset();
  paint(s);
}

void PngCanvas::circle(const geometry::Point2& c, double r, const Style& style) {
  cairo_new_sub_path(impl_->cr);
  cairo_arc(impl_->cr, c.x(), c.y(), r, 0, 6.283185307179586);
  paint(style);
}

void PngCanvas::text(const geometry::Point2& at, const std::string& text, double size, const Rgb& colour, Anchor anchor,
                     bool bold) {
  cairo_t* cr = impl_->cr;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  double x = at.x();
  if (anchor == Anchor::middle) x -= extents.x_advance / 2;
  if (anchor == Anchor::end) x -= extents.x_advance;
  cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
  cairo_move_to(cr, x, at.y());
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

std::string PngCanvas::png() const {
  std::string bytes;
  cairo_surface_flush(impl_->surface);
  const auto status = cairo_surface_write_to_png_stream(
      impl_->surface,
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &bytes);
  if (status != CAIRO_STATUS_SUCCESS) throw OutputError("cairo could not encode the PNG");
  return bytes;
}

}  // namespace itplan::render::picture
