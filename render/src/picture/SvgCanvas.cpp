#include "Canvas.hpp"

#include <itplan/core/Numbers.hpp>

#include <cstdio>

namespace itplan::render::picture {
namespace {

std::string number(double v) {
  std::string s = core::fixed_text(v, 2);
  while (!s.empty() && s.back() == '0') s.pop_back();  // 12.50 -> 12.5, 3.00 -> 3
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string style_attributes(const Style& s) {
  std::string out = " fill=\"" + (s.fill ? s.fill->hex() : std::string("none")) + "\"";
  if (s.stroke) {
    out += " stroke=\"" + s.stroke->hex() + "\" stroke-width=\"" + number(s.width) + "\"";
    out += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (s.dashed) out += " stroke-dasharray=\"" + number(4 * s.width) + " " + number(3 * s.width) + "\"";
  }
  if (s.opacity < 1.0) out += " opacity=\"" + number(s.opacity) + "\"";
  return out;
}

std::string points(const Ring& ring) {
  std::string out;
  for (const auto& p : ring) out += (out.empty() ? "" : " ") + number(p.x()) + "," + number(p.y());
  return out;
}

}  // namespace

std::string Rgb::hex() const {
  auto byte = [](double v) { return static_cast<unsigned>(v <= 0 ? 0 : v >= 1 ? 255 : v * 255 + 0.5); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(r), byte(g), byte(b));
  return buf;
}

Rgb rgb(unsigned hex) { return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0}; }

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(double width, double height, const std::string& title) {
  head_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
          number(width) + "\" height=\"" + number(height) + "\" viewBox=\"0 0 " + number(width) + " " + number(height) +
          "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<title>" + xml_escape(title) + "</title>\n";
}

void SvgCanvas::begin(const std::string& cls, const std::string& title) {
  body_ += std::string(2 * ++depth_, ' ') + "<g class=\"" + xml_escape(cls) + "\">";
  if (!title.empty()) body_ += "<title>" + xml_escape(title) + "</title>";
  body_ += "\n";
}

void SvgCanvas::end() { body_ += std::string(2 * depth_--, ' ') + "</g>\n"; }

void SvgCanvas::polygon(const std::vector<Ring>& rings, const Style& style) {
  std::string d;
  for (const auto& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      d += (i == 0 ? "M" : "L") + number(ring[i].x()) + "," + number(ring[i].y());
    if (!ring.empty()) d += "Z";
  }
  body_ += std::string(2 * depth_ + 2, ' ') + "<path d=\"" + d + "\" fill-rule=\"evenodd\"" + style_attributes(style) +
           "/>\n";
}

void SvgCanvas::polyline(const Ring& pts, const Style& style) {
  Style s = style;
  s.fill.reset();
  body_ += std::string(2 * depth_ + 2, ' ') + "<polyline points=\"" + points(pts) + "\"" + style_attributes(s) + "/>\n";
}

void SvgCanvas::circle(const geometry::Point2& c, double r, const Style& style) {
  body_ += std::string(2 * depth_ + 2, ' ') + "<circle cx=\"" + number(c.x()) + "\" cy=\"" + number(c.y()) + "\" r=\"" +
           number(r) + "\"" + style_attributes(style) + "/>\n";
}

void SvgCanvas::text(const geometry::Point2& at, const std::string& text, double size, const Rgb& colour, Anchor anchor,
                     bool bold) {
  const char* a = anchor == Anchor::start ? "start" : anchor == Anchor::middle ? "middle" : "end";
  body_ += std::string(2 * depth_ + 2, ' ') + "<text x=\"" + number(at.x()) + "\" y=\"" + number(at.y()) +
           "\" font-size=\"" + number(size) + "\" fill=\"" + colour.hex() + "\" text-anchor=\"" + a + "\"" +
           (bold ? " font-weight=\"bold\"" : "") + ">" + xml_escape(text) + "</text>\n";
}

std::string SvgCanvas::str() const { return head_ + body_ + "</svg>\n"; }

}  // namespace itplan::render::picture
