// What the pictures are drawn on: an SVG document written as text (with
// classes, so tools and tests can find each element) or a cairo image for
// PNG. Coordinates are pixels, y down.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <optional>
#include <string>
#include <vector>

namespace itplan::render::picture {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
  std::string hex() const;
};
Rgb rgb(unsigned hex);

struct Style {
  std::optional<Rgb> fill;
  std::optional<Rgb> stroke;
  double width = 1.0;  // pixels
  double opacity = 1.0;
  bool dashed = false;
};

enum class Anchor { start, middle, end };

using Ring = std::vector<geometry::Point2>;

class Canvas {
 public:
  virtual ~Canvas() = default;
  // A group of elements with a class (and an optional tooltip title).
  virtual void begin(const std::string& cls, const std::string& title = "") = 0;
  virtual void end() = 0;
  // Closed rings filled even-odd, so inner rings are holes.
  virtual void polygon(const std::vector<Ring>& rings, const Style& style) = 0;
  virtual void polyline(const Ring& points, const Style& style) = 0;
  virtual void circle(const geometry::Point2& centre, double radius, const Style& style) = 0;
  virtual void text(const geometry::Point2& at, const std::string& text, double size, const Rgb& colour,
                    Anchor anchor = Anchor::start, bool bold = false) = 0;
};

// An SVG document of the given size in pixels.
class SvgCanvas : public Canvas {
 public:
  SvgCanvas(double width, double height, const std::string& title);
  void begin(const std::string& cls, const std::string& title = "") override;
  void end() override;
  void polygon(const std::vector<Ring>& rings, const Style& style) override;
  void polyline(const Ring& points, const Style& style) override;
  void circle(const geometry::Point2& centre, double radius, const Style& style) override;
  void text(const geometry::Point2& at, const std::string& text, double size, const Rgb& colour,
            Anchor anchor = Anchor::start, bool bold = false) override;
  // The finished document.
  std::string str() const;

 private:
  std::string body_;
  std::string head_;
  int depth_ = 0;
};

// A PNG of the given size, drawn with cairo.
class PngCanvas : public Canvas {
 public:
  PngCanvas(double width, double height);
  ~PngCanvas() override;
  PngCanvas(const PngCanvas&) = delete;
  PngCanvas& operator=(const PngCanvas&) = delete;
  void begin(const std::string& cls, const std::string& title = "") override;
  void end() override;
  void polygon(const std::vector<Ring>& rings, const Style& style) override;
  void polyline(const Ring& points, const Style& style) override;
  void circle(const geometry::Point2& centre, double radius, const Style& style) override;
  void text(const geometry::Point2& at, const std::string& text, double size, const Rgb& colour,
            Anchor anchor = Anchor::start, bool bold = false) override;
  // The PNG file's bytes.
  std::string png() const;

 private:
  void paint(const Style& style);
  struct Impl;
  Impl* impl_;
};

// XML text escaping for attribute values and text.
std::string xml_escape(const std::string& text);

}  // namespace itplan::render::picture
