#include "Summary.hpp"
#include <itplan/core/Numbers.hpp>

#include <iomanip>
#include <sstream>

namespace itplan::cli {
namespace {

std::string fmt(double v) {
  std::ostringstream s = core::text_stream();
  s << std::setprecision(6) << v;
  return s.str();
}

std::string point(const geometry::Point2& p) { return "[" + fmt(p.x()) + ", " + fmt(p.y()) + "]"; }

std::string footprint(const geometry::Footprint& f) {
  if (const auto* b = std::get_if<geometry::BoxFootprint>(&f))
    return "box " + fmt(b->length) + " x " + fmt(b->width) + " m";
  if (const auto* c = std::get_if<geometry::CircleFootprint>(&f)) return "circle r " + fmt(c->radius) + " m";
  return "polygon of " + std::to_string(std::get<geometry::PolygonFootprint>(f).points.size()) + " points";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

void print_scenario_summary(std::ostream& out, const std::string& file, const io::LoadedScenario& loaded) {
  const scenario::Scenario& s = loaded.scenario;
  const auto& b = s.world.bounds;
  out << "scenario " << (s.name.empty() ? "(unnamed)" : s.name) << " (" << file << "): valid";
  if (!loaded.warnings.empty()) out << ", " << loaded.warnings.size() << " warning(s)";
  out << '\n';
  out << "world: " << fmt(b.width()) << " m x " << fmt(b.height()) << " m from (" << fmt(b.xmin) << ", " << fmt(b.ymin)
      << "); terrain kinds " << joined(s.world.kinds()) << "; " << s.world.terrain.size() << " terrain region(s), "
      << s.world.obstacles.size() << " obstacle(s)\n";
  out << "agent types: " << s.agent_types.size() << '\n';
  for (std::size_t i = 0; i < s.agent_types.size(); ++i) {
    const auto& t = s.agent_types[i];
    out << "  " << t.name << ": on " << joined(t.terrain) << ", " << footprint(t.footprint) << ", " << fmt(t.speed)
        << " m/s, " << fmt(t.angular_speed) << " rad/s, ";
    if (!t.holonomic())
      out << geometry::to_string(t.kinematics.model) << " turning no tighter than " << fmt(t.kinematics.turning_radius)
          << " m, ";
    out << "free area " << std::fixed << std::setprecision(1) << loaded.free_spaces.at(i).area() << std::defaultfloat
        << " m^2\n";
  }
  out << "robots: " << s.robots.size() << '\n';
  for (const auto& r : s.robots)
    out << "  " << r.name << " (" << r.type << ") at " << geometry::to_string(r.start) << '\n';
  out << "templates: " << s.templates.size() << '\n';
  for (const auto& t : s.templates) {
    std::vector<std::string> types;
    for (const auto& p : t.participants) types.push_back(p.type);
    out << "  " << t.name << ": " << t.participants.size() << " participants (" << joined(types) << "), hand-off cost "
        << fmt(t.handoff_cost) << " s\n";
  }
  out << "placements: " << s.placements.size() << '\n';
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const auto& p = s.placements[i];
    out << "  " << i << ": " << p.template_name;
    if (p.pose)
      out << " at " << geometry::to_string(*p.pose) << '\n';
    else
      out << " automatic, " << p.automatic->count << " between " << p.automatic->between[0] << " and "
          << p.automatic->between[1] << '\n';
  }
  out << "tasks: " << s.tasks.size() << '\n';
  for (const auto& t : s.tasks)
    out << "  " << t.name << ": " << point(t.start) << " -> " << point(t.goal) << ", radius " << fmt(t.radius) << '\n';
  const auto& p = s.planner;
  out << "planner: " << p.prm.samples << " samples, k " << p.prm.k << ", " << p.templates.template_samples
      << " template samples, resolution " << fmt(p.prm.resolution) << " m, "
      << (p.search == graph::SearchAlgorithm::astar ? "astar" : "dijkstra");
  if (s.seed) out << ", seed " << *s.seed;
  out << '\n';
}

}  // namespace itplan::cli
