// The map: world, roadmaps, placements, tasks, the task flow, robots, legend.
#include "Canvas.hpp"
#include "Palette.hpp"

#include <itplan/geometry/Footprint.hpp>
#include <itplan/io/Picture.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::io {
namespace {

using geometry::Point2;
using picture::Anchor;
using picture::Canvas;
using picture::Rgb;
using picture::Ring;
using picture::Style;

constexpr double kMargin = 30, kLegendWidth = 240, kFooter = 46;

struct Frame {
  geometry::Bounds b;
  double scale;
  Point2 px(double x, double y) const { return {kMargin + (x - b.xmin) * scale, kMargin + (b.ymax - y) * scale}; }
  Point2 px(const Point2& p) const { return px(p.x(), p.y()); }
  Ring ring(const geometry::Polygon& poly) const {
    Ring out;
    for (const auto& p : poly) out.push_back(px(p));
    return out;
  }
  double map_width() const { return b.width() * scale; }
  double map_height() const { return b.height() * scale; }
};

Frame frame_of(const scenario::Scenario& s, const PictureOptions& o) {
  const auto& b = s.world.bounds;
  double scale = o.map_width_px / std::max(b.width(), 1e-9);
  // Tall worlds: keep the picture within twice its width.
  if (b.height() * scale > 2 * o.map_width_px) scale = 2 * o.map_width_px / std::max(b.height(), 1e-9);
  return {b, scale};
}

void footprint(Canvas& c, const Frame& f, const geometry::Footprint& fp, const geometry::Pose2& pose, const Style& s) {
  if (const auto* circle = std::get_if<geometry::CircleFootprint>(&fp)) {
    c.circle(f.px(pose.x, pose.y), circle->radius * f.scale, s);
    return;
  }
  c.polygon({f.ring(geometry::world_vertices(fp, pose))}, s);
}

// A heading tick from the pose's origin, so that orientation shows.
void heading(Canvas& c, const Frame& f, const geometry::Pose2& pose, double length, const Rgb& colour) {
  c.polyline(
      {f.px(pose.x, pose.y), f.px(pose.x + length * std::cos(pose.theta), pose.y + length * std::sin(pose.theta))},
      {std::nullopt, colour, 1.5});
}

void world(Canvas& c, const Frame& f, const scenario::Scenario& s) {
  const auto kinds = s.world.kinds();
  const auto colour = [&](const std::string& kind) {
    const auto at = std::find(kinds.begin(), kinds.end(), kind) - kinds.begin();
    return picture::terrain_colour(kind, static_cast<std::size_t>(at));
  };
  const auto& b = s.world.bounds;
  c.begin("terrain", s.world.default_terrain);
  c.polygon({f.ring({{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}})},
            {colour(s.world.default_terrain), picture::kInk, 1.0});
  c.end();
  for (const auto& region : s.world.terrain) {
    c.begin("terrain", region.kind);
    std::vector<Ring> rings{f.ring(region.polygon)};
    for (const auto& hole : region.holes) rings.push_back(f.ring(hole));
    c.polygon(rings, {colour(region.kind), std::nullopt});
    c.end();
  }
  for (std::size_t i = 0; i < s.world.obstacles.size(); ++i) {
    c.begin("obstacle", "obstacle " + std::to_string(i));
    c.polygon({f.ring(s.world.obstacles[i].polygon)}, {picture::kObstacle, picture::kInk, 0.8});
    c.end();
  }
}

void roadmaps(Canvas& c, const Frame& f, const PlanDrawing& d, const scenario::Scenario& s) {
  for (std::size_t t = 0; t < d.roadmap.size(); ++t) {
    if (d.roadmap[t].empty()) continue;
    c.begin("roadmap", t < s.agent_types.size() ? s.agent_types[t].name : "");
    for (const auto& [a, b] : d.roadmap[t])
      c.polyline({f.px(a), f.px(b)}, {std::nullopt, picture::type_colour(t), 0.5, 0.35});
    c.end();
  }
}

void placements(Canvas& c, const Frame& f, const scenario::Scenario& s) {
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const auto& p = s.placements[i];
    if (!p.pose) continue;
    const auto* spec = s.find_template(p.template_name);
    c.begin("placement", "placement " + std::to_string(i) + ": " + p.template_name);
    // The template frame: a square with an arrow along its x axis.
    const Point2 o = f.px(p.pose->x, p.pose->y);
    const double r = 7;
    const Point2 ax(std::cos(p.pose->theta), -std::sin(p.pose->theta));  // y down on the picture
    const Point2 ay(-ax.y(), ax.x());
    c.polygon({{o + r * (ax + ay), o + r * (ay - ax), o - r * (ax + ay), o + r * (ax - ay)}},
              {Rgb{1, 1, 1}, picture::kInk, 1.5});
    c.polyline({o, o + 2.2 * r * ax}, {std::nullopt, picture::kInk, 2});
    c.polygon({{o + 2.6 * r * ax, o + 1.8 * r * ax + 0.5 * r * ay, o + 1.8 * r * ax - 0.5 * r * ay}},
              {picture::kInk, std::nullopt});
    if (spec) {
      for (const auto& part : spec->participants) {
        const geometry::Pose2 g = templates::tile_pose(*p.pose, part.goal);
        c.circle(f.px(g.x, g.y), 2.5, {Rgb{1, 1, 1}, picture::kInk, 1});
      }
    }
    c.text(o + Point2(r + 3, r + 12), std::to_string(i) + ": " + p.template_name, 11, picture::kInk);
    c.end();
  }
}

void tasks(Canvas& c, const Frame& f, const scenario::Scenario& s) {
  for (const auto& t : s.tasks) {
    c.begin("task", "task " + t.name);
    const double r = std::max(t.radius * f.scale, 4.0);
    c.circle(f.px(t.start), r, {std::nullopt, picture::kInk, 1.5, 1.0, true});
    c.circle(f.px(t.goal), r, {std::nullopt, picture::kInk, 1.5, 1.0, true});
    c.polygon({{f.px(t.goal) + Point2(0, -r), f.px(t.goal) + Point2(0, -r - 14), f.px(t.goal) + Point2(10, -r - 10)}},
              {picture::kInk, std::nullopt});
    c.text(f.px(t.start) + Point2(0, r + 13), t.name, 11, picture::kInk, Anchor::middle, true);
    c.end();
  }
}

void flow(Canvas& c, const Frame& f, const PlanDrawing& d) {
  for (const auto& t : d.tasks) {
    for (std::size_t i = 0; i < t.legs.size(); ++i) {
      const auto& leg = t.legs[i];
      c.begin("flow", t.name + ": " + leg.robot);
      Ring line;
      for (const auto& p : leg.path) line.push_back(f.px(p.x, p.y));
      c.polyline(line, {std::nullopt, Rgb{1, 1, 1}, 6.5});
      c.polyline(line, {std::nullopt, picture::type_colour(static_cast<std::size_t>(std::max(leg.type, 0))), 4});
      c.end();
    }
    // Numbered markers where the payload changes hands.
    int number = 0;
    for (std::size_t i = 0; i + 1 < t.legs.size(); ++i) {
      const auto& leg = t.legs[i];
      if (leg.path.empty() || t.legs[i + 1].path.empty()) continue;
      const auto& a = leg.path.back();
      const auto& b = t.legs[i + 1].path.front();
      // Above the hand-off, on a leader, so that the placement's glyph shows.
      const Point2 spot = f.px(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
      const Point2 at = spot + Point2(0, -24);
      c.begin("handoff", t.name + ": hand-off " + std::to_string(++number) + ", " + leg.robot + " to " +
                             t.legs[i + 1].robot +
                             (leg.handoff_placement ? " at placement " + std::to_string(*leg.handoff_placement) : ""));
      c.polyline({spot, at}, {std::nullopt, picture::kInk, 1.2});
      c.circle(at, 9, {picture::kHandoff, picture::kInk, 1.5});
      c.text(at + Point2(0, 4), std::to_string(number), 11, picture::kInk, Anchor::middle, true);
      c.end();
    }
  }
}

void robots(Canvas& c, const Frame& f, const scenario::Scenario& s) {
  for (const auto& r : s.robots) {
    const auto* type = s.find_agent_type(r.type);
    if (!type) continue;
    const auto t = static_cast<std::size_t>(type - s.agent_types.data());
    c.begin("robot", r.name + " (" + r.type + ")");
    footprint(c, f, type->footprint, r.start, {picture::type_colour(t), picture::kInk, 1.2});
    heading(c, f, r.start, geometry::bounding_radius(type->footprint) * 1.6, picture::kInk);
    c.text(f.px(r.start.x, r.start.y) + Point2(0, -geometry::bounding_radius(type->footprint) * f.scale - 5), r.name,
           11, picture::kInk, Anchor::middle);
    c.end();
  }
}

void problems(Canvas& c, const Frame& f, const PlanDrawing& d) {
  for (const auto& p : d.problems) {
    if (!p.at) continue;
    // Kept on the map, at its edge for a place outside the bounds.
    const Point2 raw = f.px(*p.at);
    const Point2 at(std::clamp(raw.x(), kMargin, kMargin + f.map_width()),
                    std::clamp(raw.y(), kMargin, kMargin + f.map_height()));
    c.begin("problem", p.message);
    c.circle(at, 14, {std::nullopt, picture::kProblem, 3});
    c.polyline({at + Point2(-9, -9), at + Point2(9, 9)}, {std::nullopt, picture::kProblem, 3});
    c.polyline({at + Point2(-9, 9), at + Point2(9, -9)}, {std::nullopt, picture::kProblem, 3});
    c.end();
  }
}

void scale_bar(Canvas& c, const Frame& f) {
  const double metres = picture::nice_step(f.b.width() / 5);
  const double y = kMargin + f.map_height() + 26, x0 = kMargin, x1 = kMargin + metres * f.scale;
  c.begin("scale-bar", picture::length_text(metres));
  c.polyline({{x0, y}, {x1, y}}, {std::nullopt, picture::kInk, 3});
  c.polyline({{x0, y - 6}, {x0, y + 2}}, {std::nullopt, picture::kInk, 1.5});
  c.polyline({{x1, y - 6}, {x1, y + 2}}, {std::nullopt, picture::kInk, 1.5});
  c.text({x1 + 8, y + 4}, picture::length_text(metres), 12, picture::kInk);
  c.end();
}

void legend(Canvas& c, const Frame& f, const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  double x = kMargin + f.map_width() + 24, y = kMargin + 8;
  const auto row = [&](const std::string& label) {
    c.text({x + 34, y + 4}, label, 12, picture::kInk);
    y += 22;
  };
  c.begin("legend");
  c.text({x, y}, s.name.empty() ? "scenario" : s.name, 15, picture::kInk, Anchor::start, true);
  y += 26;
  const auto kinds = s.world.kinds();
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    c.polygon({{{x, y - 6}, {x + 24, y - 6}, {x + 24, y + 8}, {x, y + 8}}},
              {picture::terrain_colour(kinds[i], i), picture::kInk, 0.8});
    row(kinds[i]);
  }
  c.polygon({{{x, y - 6}, {x + 24, y - 6}, {x + 24, y + 8}, {x, y + 8}}}, {picture::kObstacle, picture::kInk, 0.8});
  row("obstacle");
  for (std::size_t t = 0; t < s.agent_types.size(); ++t) {
    c.polyline({{x, y + 1}, {x + 24, y + 1}}, {std::nullopt, picture::type_colour(t), 4});
    row(s.agent_types[t].name + (o.roadmaps && t < d.roadmap.size() && !d.roadmap[t].empty() ? " (and roadmap)" : ""));
  }
  c.circle({x + 12, y + 1}, 8, {picture::kHandoff, picture::kInk, 1.5});
  row("hand-off, numbered");
  c.polygon({{{x + 6, y - 5}, {x + 18, y - 5}, {x + 18, y + 7}, {x + 6, y + 7}}}, {Rgb{1, 1, 1}, picture::kInk, 1.5});
  row("template placement");
  c.circle({x + 12, y + 1}, 7, {std::nullopt, picture::kInk, 1.5, 1.0, true});
  row("task start and goal");
  bool headed = false;
  for (const auto& p : d.problems) {
    if (!headed) {
      y += 8;
      c.text({x, y}, "problems", 13, picture::kProblem, Anchor::start, true);
      y += 20;
      headed = true;
    }
    // Long messages wrap at about 34 characters a line.
    std::string rest = p.message;
    while (!rest.empty()) {
      std::size_t cut = rest.size() <= 34 ? rest.size() : rest.rfind(' ', 34);
      if (cut == std::string::npos || cut == 0) cut = std::min<std::size_t>(34, rest.size());
      c.text({x, y}, rest.substr(0, cut), 11, picture::kProblem);
      y += 15;
      rest = rest.substr(std::min(rest.size(), cut + 1));
    }
    y += 6;
  }
  c.end();
}

void draw(Canvas& c, const Frame& f, const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  world(c, f, s);
  if (o.roadmaps) roadmaps(c, f, d, s);
  placements(c, f, s);
  tasks(c, f, s);
  flow(c, f, d);
  robots(c, f, s);
  problems(c, f, d);
  scale_bar(c, f);
  legend(c, f, s, d, o);
}

Point2 size_of(const Frame& f, const scenario::Scenario& s, const PlanDrawing& d) {
  const double legend_rows = static_cast<double>(s.world.kinds().size() + s.agent_types.size() + 5);
  const double legend_height = 60 + 22 * legend_rows + 60.0 * static_cast<double>(d.problems.size());
  return {2 * kMargin + f.map_width() + kLegendWidth,
          std::max(2 * kMargin + f.map_height() + kFooter, kMargin + legend_height)};
}

}  // namespace

std::string map_svg(const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  const Frame f = frame_of(s, o);
  const Point2 size = size_of(f, s, d);
  picture::SvgCanvas c(size.x(), size.y(), "itplan: " + (s.name.empty() ? std::string("scenario") : s.name));
  c.begin("background");
  c.polygon({{{0, 0}, {size.x(), 0}, {size.x(), size.y()}, {0, size.y()}}}, {Rgb{1, 1, 1}, std::nullopt});
  c.end();
  draw(c, f, s, d, o);
  return c.str();
}

std::string map_png(const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  const Frame f = frame_of(s, o);
  const Point2 size = size_of(f, s, d);
  picture::PngCanvas c(size.x(), size.y());
  c.polygon({{{0, 0}, {size.x(), 0}, {size.x(), size.y()}, {0, size.y()}}}, {Rgb{1, 1, 1}, std::nullopt});
  draw(c, f, s, d, o);
  return c.png();
}

}  // namespace itplan::io
