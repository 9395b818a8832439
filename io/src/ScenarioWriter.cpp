#include <itplan/core/Numbers.hpp>
#include <itplan/io/ScenarioWriter.hpp>

#include <sstream>
#include <variant>

namespace itplan::io {
// JSON's escapes are a subset of YAML's.
std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (u < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else
      out += c;
  }
  return out + "\"";
}

namespace {

std::string quoted(const std::string& s) { return yaml_quoted(s); }

std::string point(const geometry::Point2& p) {
  return "[" + core::exact_text(p.x()) + ", " + core::exact_text(p.y()) + "]";
}
std::string pose(const geometry::Pose2& p) {
  return "[" + core::exact_text(p.x) + ", " + core::exact_text(p.y) + ", " + core::exact_text(p.theta) + "]";
}
std::string polygon(const geometry::Polygon& poly) {
  std::string out = "[";
  for (std::size_t i = 0; i < poly.size(); ++i) out += (i ? ", " : "") + point(poly[i]);
  return out + "]";
}

std::string footprint(const geometry::Footprint& f) {
  if (const auto* box = std::get_if<geometry::BoxFootprint>(&f))
    return "{box: [" + core::exact_text(box->length) + ", " + core::exact_text(box->width) + "]}";
  if (const auto* circle = std::get_if<geometry::CircleFootprint>(&f))
    return "{circle: " + core::exact_text(circle->radius) + "}";
  return "{polygon: " + polygon(std::get<geometry::PolygonFootprint>(f).points) + "}";
}

}  // namespace

std::string world_yaml(const geometry::World& w) {
  std::ostringstream y = core::text_stream();
  const auto& b = w.bounds;
  y << "world:\n  bounds: [" << core::exact_text(b.xmin) << ", " << core::exact_text(b.ymin) << ", "
    << core::exact_text(b.xmax) << ", " << core::exact_text(b.ymax)
    << "]\n  default_terrain: " << quoted(w.default_terrain) << '\n';
  if (const auto& g = w.georef) y << "  georef: {crs: " << quoted(g->crs) << ", origin: " << point(g->origin) << "}\n";
  y << "  terrain:" << (w.terrain.empty() ? " []" : "") << '\n';
  for (const auto& r : w.terrain) {
    y << "    - kind: " << quoted(r.kind) << "\n      polygon: " << polygon(r.polygon) << '\n';
    if (!r.holes.empty()) {
      y << "      holes: [";
      for (std::size_t i = 0; i < r.holes.size(); ++i) y << (i ? ", " : "") << polygon(r.holes[i]);
      y << "]\n";
    }
  }
  y << "  obstacles:" << (w.obstacles.empty() ? " []" : "") << '\n';
  for (const auto& o : w.obstacles) y << "    - polygon: " << polygon(o.polygon) << '\n';

  return y.str();
}

std::string scenario_yaml(const scenario::Scenario& s) {
  std::ostringstream y = core::text_stream();
  y << "version: 1\n";
  if (!s.name.empty()) y << "name: " << quoted(s.name) << '\n';
  if (s.seed) y << "seed: " << *s.seed << '\n';
  y << "\n" << world_yaml(s.world);
  y << "\nagent_types:\n";
  for (const auto& t : s.agent_types) {
    y << "  " << quoted(t.name) << ":\n    terrain: [";
    for (std::size_t i = 0; i < t.terrain.size(); ++i) y << (i ? ", " : "") << quoted(t.terrain[i]);
    y << "]\n    footprint: " << footprint(t.footprint) << "\n    speed: " << core::exact_text(t.speed)
      << "\n    angular_speed: " << core::exact_text(t.angular_speed) << '\n';
    if (!t.holonomic())
      y << "    kinematics: {model: " << geometry::to_string(t.kinematics.model)
        << ", turning_radius: " << core::exact_text(t.kinematics.turning_radius) << "}\n";
  }
  y << "\nrobots:\n";
  for (const auto& r : s.robots)
    y << "  - {name: " << quoted(r.name) << ", type: " << quoted(r.type) << ", start: " << pose(r.start) << "}\n";

  y << "\ntemplates:" << (s.templates.empty() ? " {}" : "") << '\n';
  for (const auto& t : s.templates) {
    y << "  " << quoted(t.name) << ":\n    handoff_cost: " << core::exact_text(t.handoff_cost)
      << "\n    participants:\n";
    for (const auto& p : t.participants) {
      std::string types = quoted(p.type);
      for (const auto& other : p.alternatives) types += ", " + quoted(other);
      if (!p.alternatives.empty()) types = "[" + types + "]";
      y << "      - {type: " << types << ", start: " << pose(p.start) << ", goal: " << pose(p.goal) << "}\n";
    }
  }
  y << "\nplacements:" << (s.placements.empty() ? " []" : "") << '\n';
  for (const auto& p : s.placements) {
    y << "  - {template: " << quoted(p.template_name) << ", ";
    if (p.pose)
      y << "pose: " << pose(*p.pose) << "}\n";
    else
      y << "auto: {count: " << p.automatic->count << ", between: [" << quoted(p.automatic->between[0]) << ", "
        << quoted(p.automatic->between[1]) << "]}}\n";
  }
  y << "\ntasks:" << (s.tasks.empty() ? " []" : "") << '\n';
  for (const auto& t : s.tasks)
    y << "  - {name: " << quoted(t.name) << ", start: " << point(t.start) << ", goal: " << point(t.goal)
      << ", radius: " << core::exact_text(t.radius)
      << (t.release != 0.0 ? ", release: " + core::exact_text(t.release) : std::string()) << "}\n";
  const auto& p = s.planner;
  y << "\nplanner:\n  samples: " << p.prm.samples << "\n  k: " << p.prm.k
    << "\n  template_samples: " << p.templates.template_samples
    << "\n  resolution: " << core::exact_text(p.prm.resolution)
    << "\n  search: " << (p.search == graph::SearchAlgorithm::astar ? "astar" : "dijkstra") << '\n';
  if (!p.smoothing) y << "  smoothing: false\n";
  if (!p.detours) y << "  detours: false\n";
  if (p.insertion == scenario::Insertion::order) y << "  insertion: order\n";
  if (p.improvement_iterations != scenario::PlannerSettings{}.improvement_iterations)
    y << "  improvement: {iterations: " << p.improvement_iterations << "}\n";
  return y.str();
}

}  // namespace itplan::io
