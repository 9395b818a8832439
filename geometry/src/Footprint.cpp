#include <itplan/geometry/Footprint.hpp>
#include <itplan/geometry/PolygonCheck.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::geometry {
namespace {
template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;  // clang 14 does not deduce aggregates yet
}  // namespace

double bounding_radius(const Footprint& footprint) {
  return std::visit(Overloaded{[](const BoxFootprint& b) { return 0.5 * std::hypot(b.length, b.width); },
                               [](const CircleFootprint& c) { return c.radius; },
                               [](const PolygonFootprint& p) {
                                 double r = 0.0;
                                 for (const auto& v : p.points) r = std::max(r, v.norm());
                                 return r;
                               }},
                    footprint);
}

Point2 interior_point(const Footprint& footprint) {
  if (const auto* p = std::get_if<PolygonFootprint>(&footprint)) {
    Point2 sum = Point2::Zero();
    for (const auto& v : p->points) sum += v;
    return p->points.empty() ? sum : Point2(sum / static_cast<double>(p->points.size()));
  }
  return Point2::Zero();
}

std::vector<Point2> regular_polygon(const Point2& centre, double radius, int sides) {
  std::vector<Point2> out;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / sides;
    out.push_back(centre + radius * Point2(std::cos(a), std::sin(a)));
  }
  return out;
}

std::vector<Point2> world_vertices(const Footprint& footprint, const Pose2& pose) {
  std::vector<Point2> local;
  if (const auto* b = std::get_if<BoxFootprint>(&footprint)) {
    const double hl = 0.5 * b->length, hw = 0.5 * b->width;
    local = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
  } else if (const auto* p = std::get_if<PolygonFootprint>(&footprint)) {
    local = p->points;
    if (signed_area(local) < 0.0) std::reverse(local.begin(), local.end());
  }
  for (auto& v : local) v = pose.transform(v);
  return local;
}

double footprint_area(const Footprint& footprint) {
  return std::visit(Overloaded{[](const BoxFootprint& b) { return b.length * b.width; },
                               [](const CircleFootprint& c) { return std::numbers::pi * c.radius * c.radius; },
                               [](const PolygonFootprint& p) { return std::abs(signed_area(p.points)); }},
                    footprint);
}

}  // namespace itplan::geometry
