// The map: world, roadmaps, placements, tasks, the task flow, robots, legend.
#include "Canvas.hpp"
#include "Labels.hpp"
#include "MapFrame.hpp"
#include "Palette.hpp"

#include <itplan/io/Palette.hpp>

#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Footprint.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::render {
namespace {

using geometry::Point2;
using picture::Anchor;
using picture::Box;
using picture::Canvas;
using picture::LabelPlacer;
using picture::PlacedLabel;
using picture::Rgb;
using picture::Ring;
using picture::Style;

// Room left of the map for the y axis' labels, above it, beside it for the
// legend, and below it for the x axis and the scale bar.
constexpr double kLeft = 62, kMargin = 30, kLegendWidth = 250, kFooter = 82;

struct Frame {
  geometry::Bounds b;
  double scale;
  Point2 px(double x, double y) const { return {kLeft + (x - b.xmin) * scale, kMargin + (b.ymax - y) * scale}; }
  Point2 px(const Point2& p) const { return px(p.x(), p.y()); }
  Ring ring(const geometry::Polygon& poly) const {
    Ring out;
    for (const auto& p : poly) out.push_back(px(p));
    return out;
  }
  double map_width() const { return b.width() * scale; }
  double map_height() const { return b.height() * scale; }
  Box map_box() const { return {kLeft, kMargin, kLeft + map_width(), kMargin + map_height()}; }
};

// A hand-off marker: the spot where the payload changes hands, and the
// marker's place on a leader from it (fanned out where spots coincide).
struct Marker {
  Point2 spot, at;
  std::string label;  // "A1": the task's letter, the hand-off's number within the task
  std::string title;
  std::size_t task = 0;
};

// Where every label goes, decided before anything is drawn.
struct Layout {
  std::vector<Marker> markers;
  std::vector<PlacedLabel> robots, starts, goals, placements;
};

constexpr double kMarkerRadius = 10;
// A robot is drawn at least this large (its bounding radius, and across
// its narrowest, in pixels), so that a truck and a long thin ferry show on
// a 150 km map; at its true size where that is larger.
constexpr double kMinRobotRadius = 7, kMinRobotWidth = 5;

// The footprint's extent across its narrowest, in metres (about, for polygons: of its box).
double narrowest(const geometry::Footprint& fp) {
  if (const auto* box = std::get_if<geometry::BoxFootprint>(&fp)) return std::min(box->length, box->width);
  if (const auto* circle = std::get_if<geometry::CircleFootprint>(&fp)) return 2 * circle->radius;
  const auto& points = std::get<geometry::PolygonFootprint>(fp).points;
  if (points.empty()) return 0.0;
  Point2 lo = points.front(), hi = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return std::min(hi.x() - lo.x(), hi.y() - lo.y());
}

// How much a robot of this footprint is enlarged to be seen (1: true size).
double enlargement(const Frame& f, const geometry::Footprint& fp) {
  const double r = geometry::bounding_radius(fp) * f.scale, w = narrowest(fp) * f.scale;
  if (!(r > 0) || !(w > 0)) return 1.0;
  return std::max({1.0, kMinRobotRadius / r, kMinRobotWidth / w});
}

Frame frame_of(const scenario::Scenario& s, const PictureOptions& o) {
  const auto& b = s.world.bounds;
  double scale = o.map_width_px / std::max(b.width(), 1e-9);
  // Tall worlds: keep the picture within twice its width.
  if (b.height() * scale > 2 * o.map_width_px) scale = 2 * o.map_width_px / std::max(b.height(), 1e-9);
  return {b, scale};
}

// The footprint at `pose`, enlarged `times` about the pose's origin.
void footprint(Canvas& c, const Frame& f, const geometry::Footprint& fp, const geometry::Pose2& pose, const Style& s,
               double times = 1) {
  if (const auto* circle = std::get_if<geometry::CircleFootprint>(&fp)) {
    c.circle(f.px(pose.x, pose.y), circle->radius * f.scale * times, s);
    return;
  }
  const Point2 o = f.px(pose.x, pose.y);
  Ring ring = f.ring(geometry::world_vertices(fp, pose));
  for (auto& p : ring) p = o + times * (p - o);
  c.polygon({ring}, s);
}

// A heading tick from the pose's origin, so that orientation shows.
void heading(Canvas& c, const Frame& f, const geometry::Pose2& pose, double length, const Rgb& colour) {
  c.polyline(
      {f.px(pose.x, pose.y), f.px(pose.x + length * std::cos(pose.theta), pose.y + length * std::sin(pose.theta))},
      {std::nullopt, colour, 1.5});
}

void world(Canvas& c, const Frame& f, const scenario::Scenario& s) {
  const auto colour = [&](const std::string& kind) { return picture::rgb(io::terrain_hex(s.world, kind)); };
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

void placements(Canvas& c, const Frame& f, const scenario::Scenario& s, const Layout& layout) {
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
      // Each participant's interaction pose, in its type's colour.
      for (const auto& part : spec->participants) {
        const geometry::Pose2 g = templates::tile_pose(*p.pose, part.goal);
        const int type = s.agent_type_index(part.type);
        c.circle(f.px(g.x, g.y), 3.2,
                 {type >= 0 ? picture::type_colour(static_cast<std::size_t>(type)) : Rgb{1, 1, 1}, Rgb{1, 1, 1}, 1});
      }
    }
    const PlacedLabel& label = layout.placements[i];
    c.text(label.at, std::to_string(i) + ": " + p.template_name, 11, picture::kInk, label.anchor);
    c.end();
  }
}

std::string task_label(std::size_t i, const std::string& name) { return picture::task_letter(i) + ": " + name; }

void tasks(Canvas& c, const Frame& f, const scenario::Scenario& s, const Layout& layout) {
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const auto& t = s.tasks[i];
    const Rgb colour = picture::task_colour(i);
    c.begin("task", "task " + task_label(i, t.name));
    const double r = std::max(t.radius * f.scale, 4.0);
    c.circle(f.px(t.start), r, {std::nullopt, colour, 1.8, 1.0, true});
    c.circle(f.px(t.goal), r, {std::nullopt, colour, 1.8, 1.0, true});
    // The goal's flag: a pole and a pennant.
    const Point2 g = f.px(t.goal);
    c.polyline({g, g + Point2(0, -r - 14)}, {std::nullopt, picture::kInk, 1.5});
    c.polygon({{g + Point2(0, -r - 14), g + Point2(11, -r - 10.5), g + Point2(0, -r - 7)}}, {colour, picture::kInk, 1});
    c.text(layout.starts[i].at, task_label(i, t.name), 11, colour, layout.starts[i].anchor, true);
    c.text(layout.goals[i].at, task_label(i, t.name) + " (goal)", 11, colour, layout.goals[i].anchor, true);
    c.end();
  }
}

// Task letters are those of the drawing's tasks (a query's, or the scenario's).
std::vector<Marker> handoff_markers(const Frame& f, const PlanDrawing& d) {
  std::vector<Marker> out;
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    const auto& t = d.tasks[k];
    int number = 0;
    for (std::size_t i = 0; i + 1 < t.legs.size(); ++i) {
      const auto& leg = t.legs[i];
      if (leg.path.empty() || t.legs[i + 1].path.empty()) continue;
      const auto& a = leg.path.back();
      const auto& b = t.legs[i + 1].path.front();
      Marker m;
      m.spot = f.px(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
      m.label = picture::task_letter(k) + std::to_string(++number);
      m.title = t.name + ": hand-off " + m.label + ", " + leg.robot + " to " + t.legs[i + 1].robot +
                (leg.handoff_placement ? " at placement " + std::to_string(*leg.handoff_placement) : "");
      m.task = k;
      out.push_back(std::move(m));
    }
  }
  // Each marker stands above its spot on a leader; where that place is taken
  // by an earlier marker it swings out to either side (by the angle that
  // keeps neighbours on the leader apart, within 80 degrees of upright), then
  // takes a longer leader, so that markers at a shared dock stay apart.
  std::vector<Point2> placed;
  const double apart = 2 * kMarkerRadius + 3;
  constexpr std::size_t kMaxSpread = 2000;  // each tests every earlier one: past this many, straight up
  for (auto& m : out) {
    bool found = placed.size() >= kMaxSpread;
    if (found) m.at = m.spot + Point2(0, -26);
    for (const double leader : {26.0, 46.0, 66.0, 86.0, 106.0}) {
      const double step = 2 * std::asin(std::min(1.0, apart / (2 * leader)));
      for (int k = 0; k < 9 && !found; ++k) {
        const int side = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, 1, -1, 2, -2, ...
        if (std::abs(side * step) > 80 * std::numbers::pi / 180) break;
        const double angle = -std::numbers::pi / 2 + side * step;
        const Point2 at = m.spot + leader * Point2(std::cos(angle), std::sin(angle));
        found = std::all_of(placed.begin(), placed.end(), [&](const Point2& p) { return (p - at).norm() >= apart; });
        if (found) m.at = at;
      }
      if (found) break;
    }
    if (!found) m.at = m.spot + Point2(0, -26);
    placed.push_back(m.at);
  }
  return out;
}

void flow(Canvas& c, const Frame& f, const PlanDrawing& d, const Layout& layout) {
  for (std::size_t k = 0; k < d.tasks.size(); ++k) {
    const auto& t = d.tasks[k];
    for (const auto& leg : t.legs) {
      c.begin("flow", t.name + ": " + leg.robot);
      Ring line;
      for (const auto& p : leg.path) line.push_back(f.px(p.x, p.y));
      // The task's colour, outlined in the colour of the agent type that carries it.
      c.polyline(line, {std::nullopt, Rgb{1, 1, 1}, 8.5});
      c.polyline(line, {std::nullopt, picture::type_colour(static_cast<std::size_t>(std::max(leg.type, 0))), 6.5});
      c.polyline(line, {std::nullopt, picture::task_colour(k), 2.8});
      c.end();
    }
  }
  for (const auto& m : layout.markers) {
    c.begin("handoff", m.title);
    c.polyline({m.spot, m.at}, {std::nullopt, picture::kInk, 1.2});
    c.circle(m.spot, 2.5, {picture::kInk, std::nullopt});
    c.circle(m.at, kMarkerRadius + 1, {picture::kHandoff, picture::task_colour(m.task), 2.2});
    c.text(m.at + Point2(0, 3.5), m.label, m.label.size() > 2 ? 9 : 10, picture::kInk, Anchor::middle, true);
    c.end();
  }
}

void robots(Canvas& c, const Frame& f, const scenario::Scenario& s, const Layout& layout) {
  // Larger robots first, so that a truck on its ferry shows on it.
  std::vector<std::size_t> order(s.robots.size());
  std::vector<double> drawn(s.robots.size(), 0.0);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    order[i] = i;
    if (const auto* type = s.find_agent_type(s.robots[i].type))
      drawn[i] = geometry::bounding_radius(type->footprint) * enlargement(f, type->footprint);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return drawn[a] > drawn[b]; });
  for (const std::size_t i : order) {
    const auto& r = s.robots[i];
    const auto* type = s.find_agent_type(r.type);
    if (!type) continue;
    const auto t = static_cast<std::size_t>(type - s.agent_types.data());
    const double times = enlargement(f, type->footprint);
    c.begin("robot", r.name + " (" + r.type + ")" + (times > 1 ? ", drawn larger than its size" : ""));
    footprint(c, f, type->footprint, r.start, {picture::type_colour(t), picture::kInk, 1.2}, times);
    heading(c, f, r.start, geometry::bounding_radius(type->footprint) * 1.6 * times, picture::kInk);
    c.text(layout.robots[i].at, r.name, 11, picture::kInk, layout.robots[i].anchor);
    c.end();
  }
}

void problems(Canvas& c, const Frame& f, const PlanDrawing& d) {
  for (const auto& p : d.problems) {
    if (!p.at) continue;
    // Kept on the map, at its edge for a place outside the bounds.
    const Point2 raw = f.px(*p.at);
    const Point2 at(std::clamp(raw.x(), kLeft, kLeft + f.map_width()),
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
  const double y = kMargin + f.map_height() + 62, x0 = kLeft, x1 = kLeft + metres * f.scale;
  c.begin("scale-bar", picture::length_text(metres));
  c.polyline({{x0, y}, {x1, y}}, {std::nullopt, picture::kInk, 3});
  c.polyline({{x0, y - 6}, {x0, y + 2}}, {std::nullopt, picture::kInk, 1.5});
  c.polyline({{x1, y - 6}, {x1, y + 2}}, {std::nullopt, picture::kInk, 1.5});
  c.text({x1 + 8, y + 4}, picture::length_text(metres), 12, picture::kInk);
  c.end();
}

std::string coordinate_text(double v) { return core::number_text(std::abs(v) < 1e-9 ? 0.0 : v); }

// Ticks along the bottom and the left of the map, in metres of the world,
// or in kilometres where the ticks are a kilometre or more apart.
void axes(Canvas& c, const Frame& f) {
  const double step = picture::nice_step(std::max(f.b.width(), f.b.height()) / 8);
  const bool km = step >= 1000;
  const double unit = km ? 1000 : 1;
  const std::string suffix = km ? " (km)" : " (m)";
  const double bottom = kMargin + f.map_height();
  c.begin("axis", km ? "x and y in kilometres" : "x and y in metres");
  for (double x = std::ceil(f.b.xmin / step) * step; x <= f.b.xmax + 1e-9 * step; x += step) {
    const double px = f.px(x, f.b.ymin).x();
    c.polyline({{px, bottom}, {px, bottom + 5}}, {std::nullopt, picture::kInk, 1});
    c.text({px, bottom + 18}, coordinate_text(x / unit), 11, picture::kInk, Anchor::middle);
  }
  for (double y = std::ceil(f.b.ymin / step) * step; y <= f.b.ymax + 1e-9 * step; y += step) {
    const double py = f.px(f.b.xmin, y).y();
    c.polyline({{kLeft - 5, py}, {kLeft, py}}, {std::nullopt, picture::kInk, 1});
    c.text({kLeft - 8, py + 4}, coordinate_text(y / unit), 11, picture::kInk, Anchor::end);
  }
  c.text({kLeft + f.map_width(), bottom + 34}, "x" + suffix, 11, picture::kInk, Anchor::end);
  c.text({kLeft - 8, kMargin - 10}, "y" + suffix, 11, picture::kInk, Anchor::end);
  c.end();
}

void legend(Canvas& c, const Frame& f, const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  double x = kLeft + f.map_width() + 24, y = kMargin + 8;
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
    c.polyline({{x, y + 1}, {x + 24, y + 1}}, {std::nullopt, picture::type_colour(t), 6.5});
    row(s.agent_types[t].name + (o.roadmaps && t < d.roadmap.size() && !d.roadmap[t].empty() ? " (and roadmap)" : ""));
  }
  c.circle({x + 12, y + 1}, 9, {picture::kHandoff, picture::kInk, 1.5});
  c.text({x + 12, y + 4.5}, "A1", 9, picture::kInk, Anchor::middle, true);
  row("hand-off: task A's first");
  c.polygon({{{x + 6, y - 5}, {x + 18, y - 5}, {x + 18, y + 7}, {x + 6, y + 7}}}, {Rgb{1, 1, 1}, picture::kInk, 1.5});
  row("template placement");
  c.circle({x + 12, y + 1}, 7, {std::nullopt, picture::kInk, 1.5, 1.0, true});
  row("task start and goal (flag)");
  // The tasks that have a line on the map, each in its colour, over the type's.
  const std::size_t shown = d.tasks.empty() ? s.tasks.size() : d.tasks.size();
  if (shown > 0) {
    y += 8;
    c.text({x, y}, "tasks (line: task, outline: type)", 12, picture::kInk, Anchor::start, true);
    y += 20;
  }
  for (std::size_t k = 0; k < shown; ++k) {
    c.polyline({{x, y + 1}, {x + 24, y + 1}}, {std::nullopt, picture::task_colour(k), 3});
    row(task_label(k, d.tasks.empty() ? s.tasks[k].name : d.tasks[k].name));
  }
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

// Every label's place, clear of markers, glyphs, footprints and each other:
// robots' names first, then the tasks', then the placements'.
Layout layout_of(const Frame& f, const scenario::Scenario& s, const PlanDrawing& d) {
  Layout out;
  out.markers = handoff_markers(f, d);
  LabelPlacer placer(f.map_box());
  for (const auto& m : out.markers) placer.block_circle(m.at, kMarkerRadius + 2);
  for (const auto& p : s.placements)
    if (p.pose) placer.block_circle(f.px(p.pose->x, p.pose->y), 10);
  std::vector<double> radius(s.robots.size(), 0.0);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (const auto* type = s.find_agent_type(s.robots[i].type))
      radius[i] = geometry::bounding_radius(type->footprint) * f.scale * enlargement(f, type->footprint);
    placer.block_circle(f.px(s.robots[i].start.x, s.robots[i].start.y), radius[i]);
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i)
    out.robots.push_back(
        placer.place(f.px(s.robots[i].start.x, s.robots[i].start.y), s.robots[i].name, 11, radius[i] + 3));
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const double r = std::max(s.tasks[i].radius * f.scale, 4.0);
    const std::string label = task_label(i, s.tasks[i].name);
    out.starts.push_back(placer.place(f.px(s.tasks[i].start), label, 11, r + 3, true));
    out.goals.push_back(placer.place(f.px(s.tasks[i].goal), label + " (goal)", 11, r + 16, true));
  }
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const auto& p = s.placements[i];
    const Point2 at = p.pose ? f.px(p.pose->x, p.pose->y) : Point2(0, 0);
    out.placements.push_back(placer.place(at, std::to_string(i) + ": " + p.template_name, 11, 11));
  }
  return out;
}

void draw(Canvas& c, const Frame& f, const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  const Layout layout = layout_of(f, s, d);
  world(c, f, s);
  if (o.roadmaps) roadmaps(c, f, d, s);
  axes(c, f);
  placements(c, f, s, layout);
  tasks(c, f, s, layout);
  flow(c, f, d, layout);
  robots(c, f, s, layout);
  problems(c, f, d);
  scale_bar(c, f);
  legend(c, f, s, d, o);
}

Point2 size_of(const Frame& f, const scenario::Scenario& s, const PlanDrawing& d) {
  const std::size_t shown = d.tasks.empty() ? s.tasks.size() : d.tasks.size();
  const double legend_rows = static_cast<double>(s.world.kinds().size() + s.agent_types.size() + 5 + shown);
  const double legend_height = 90 + 22 * legend_rows + 60.0 * static_cast<double>(d.problems.size());
  return {kLeft + kMargin + f.map_width() + kLegendWidth,
          std::max(2 * kMargin + f.map_height() + kFooter, kMargin + legend_height)};
}

}  // namespace

picture::MapFrame picture::map_frame(const scenario::Scenario& s, const PlanDrawing& d, const PictureOptions& o) {
  const Frame f = frame_of(s, o);
  const Point2 size = size_of(f, s, d);
  return {kLeft, kMargin, f.scale, f.b.xmin, f.b.ymax, size.x(), size.y()};
}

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

}  // namespace itplan::render
