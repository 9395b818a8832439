// The version-1 scenario file's sections, read into the model (pass 2 of
// io/src/ScenarioLoader.cpp).
#include "detail/ScenarioSections.hpp"

#include <itplan/core/Numbers.hpp>

#include <numbers>

namespace itplan::io::detail {

void ScenarioReader::read_version(const YAML::Node& root) {
  const YAML::Node v = field(root, "", "version", true, "expected 'version: 1'");
  if (!v.IsDefined()) return;
  if (const auto n = integer(v, "version"); n && *n != 1)
    error(v, "version", "unsupported version " + std::to_string(*n) + "; this itplan reads version 1");
}

void ScenarioReader::read_world(const YAML::Node& node, geometry::World& world) {
  if (!expect_map(node, "world", {"bounds", "default_terrain", "terrain", "obstacles", "georef"})) return;
  if (const YAML::Node b = field(node, "world", "bounds", true, "expected [xmin, ymin, xmax, ymax]"); b.IsDefined()) {
    if (const auto v = numbers(b, "world.bounds", 4, "bounds [xmin, ymin, xmax, ymax]"))
      world.bounds = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }
  if (const YAML::Node d = field(node, "world", "default_terrain", true, "expected a terrain kind"); d.IsDefined())
    world.default_terrain = text(d, "world.default_terrain").value_or("");
  if (const YAML::Node g = node["georef"]; g.IsDefined() && expect_map(g, "world.georef", {"crs", "origin"})) {
    geometry::Georef georef;
    if (const YAML::Node c = field(g, "world.georef", "crs", true, "expected a CRS such as \"EPSG:32618\"");
        c.IsDefined())
      georef.crs = text(c, "world.georef.crs").value_or("");
    if (const YAML::Node o = field(g, "world.georef", "origin", true, "expected [x, y] in the CRS"); o.IsDefined()) {
      if (const auto v = numbers(o, "world.georef.origin", 2, "origin [x, y]")) georef.origin = {(*v)[0], (*v)[1]};
    }
    world.georef = georef;
  }
  each_item(node["terrain"], "world.terrain", "terrain regions", [&](const YAML::Node& r, const std::string& path) {
    if (!expect_map(r, path, {"kind", "polygon", "holes"})) return;
    geometry::TerrainRegion region;
    if (const YAML::Node k = field(r, path, "kind", true, "expected a terrain kind"); k.IsDefined())
      region.kind = text(k, join(path, "kind")).value_or("");
    if (const YAML::Node p = field(r, path, "polygon", true, "expected a list of [x, y] points"); p.IsDefined())
      region.polygon = polygon(p, join(path, "polygon")).value_or(geometry::Polygon{});
    each_item(r["holes"], join(path, "holes"), "polygons", [&](const YAML::Node& h, const std::string& hp) {
      region.holes.push_back(polygon(h, hp).value_or(geometry::Polygon{}));
    });
    world.terrain.push_back(std::move(region));
  });
  each_item(node["obstacles"], "world.obstacles", "obstacles", [&](const YAML::Node& o, const std::string& path) {
    if (!expect_map(o, path, {"polygon"})) return;
    geometry::Obstacle obstacle;
    if (const YAML::Node p = field(o, path, "polygon", true, "expected a list of [x, y] points"); p.IsDefined())
      obstacle.polygon = polygon(p, join(path, "polygon")).value_or(geometry::Polygon{});
    world.obstacles.push_back(std::move(obstacle));
  });
}

void ScenarioReader::read_footprint(const YAML::Node& node, const std::string& path, geometry::Footprint& out) {
  if (!expect_map(node, path, {"box", "circle", "polygon"})) return;
  const int given = node["box"].IsDefined() + node["circle"].IsDefined() + node["polygon"].IsDefined();
  if (given != 1) {
    error(node, path,
          "expected exactly one of {box: [length, width]}, {circle: radius} and {polygon: [...]}, found " +
              std::to_string(given));
    return;
  }
  if (const YAML::Node b = node["box"]; b.IsDefined()) {
    if (const auto v = numbers(b, join(path, "box"), 2, "a box [length, width]"))
      out = geometry::BoxFootprint{(*v)[0], (*v)[1]};
  } else if (const YAML::Node c = node["circle"]; c.IsDefined()) {
    if (const auto r = number(c, join(path, "circle"))) out = geometry::CircleFootprint{*r};
  } else if (const auto p = polygon(node["polygon"], join(path, "polygon"))) {
    out = geometry::PolygonFootprint{*p};
  }
}

void ScenarioReader::read_kinematics(const YAML::Node& node, const std::string& path, geometry::AgentType& type) {
  if (!expect_map(node, path, {"model", "turning_radius"})) return;
  constexpr const char* models = "holonomic, dubins or reeds_shepp";
  const YAML::Node m = field(node, path, "model", true, "expected holonomic, dubins or reeds_shepp");
  if (!m.IsDefined()) return;
  const std::optional<std::string> model = text(m, join(path, "model"));
  if (!model) return;
  if (*model == "holonomic") {
    type.kinematics.model = geometry::MotionModel::holonomic;
  } else if (*model == "dubins") {
    type.kinematics.model = geometry::MotionModel::dubins;
  } else if (*model == "reeds_shepp") {
    type.kinematics.model = geometry::MotionModel::reeds_shepp;
  } else {
    error(m, join(path, "model"), "expected " + std::string(models) + ", found '" + *model + "'");
    return;
  }
  const YAML::Node r = node["turning_radius"];
  if (type.kinematics.model == geometry::MotionModel::holonomic) {
    if (r.IsDefined()) error(r, join(path, "turning_radius"), "a holonomic type has no turning radius");
    return;
  }
  if (const YAML::Node radius = field(node, path, "turning_radius", true, "expected metres"); radius.IsDefined())
    type.kinematics.turning_radius = number(radius, join(path, "turning_radius")).value_or(1.0);
}

void ScenarioReader::read_agent_type(const std::string& name, const YAML::Node& node, const std::string& path,
                                     scenario::Scenario& s) {
  geometry::AgentType type;
  type.name = name;
  if (expect_map(node, path, {"terrain", "footprint", "speed", "angular_speed", "kinematics"})) {
    if (const YAML::Node t = field(node, path, "terrain", true, "expected a list of terrain kinds"); t.IsDefined()) {
      each_item(t, join(path, "terrain"), "terrain kinds", [&](const YAML::Node& k, const std::string& kp) {
        if (const auto kind = text(k, kp)) type.terrain.push_back(*kind);
      });
    }
    if (const YAML::Node f =
            field(node, path, "footprint", true, "expected {box: [l, w]}, {circle: r} or {polygon: [...]}");
        f.IsDefined())
      read_footprint(f, join(path, "footprint"), type.footprint);
    if (const YAML::Node v = field(node, path, "speed", true, "expected metres per second"); v.IsDefined())
      type.speed = number(v, join(path, "speed")).value_or(1.0);
    if (const YAML::Node w = node["angular_speed"]; w.IsDefined())
      type.angular_speed = number(w, join(path, "angular_speed")).value_or(1.0);
    if (const YAML::Node k = node["kinematics"]; k.IsDefined()) read_kinematics(k, join(path, "kinematics"), type);
  }
  s.agent_types.push_back(std::move(type));
}

void ScenarioReader::read_template(const std::string& name, const YAML::Node& node, const std::string& path,
                                   scenario::Scenario& s) {
  templates::TemplateSpec spec;
  spec.name = name;
  if (expect_map(node, path, {"handoff_cost", "participants"})) {
    if (const YAML::Node w = field(node, path, "handoff_cost", true, "expected seconds"); w.IsDefined())
      spec.handoff_cost = number(w, join(path, "handoff_cost")).value_or(0.0);
    const YAML::Node ps = field(node, path, "participants", true, "expected a list of {type, start, goal}");
    each_item(ps, join(path, "participants"), "participants", [&](const YAML::Node& p, const std::string& pp) {
      if (!expect_map(p, pp, {"type", "start", "goal"})) return;
      templates::Participant participant;
      if (const YAML::Node t = field(p, pp, "type", true, "expected an agent type or a list of them"); t.IsDefined()) {
        if (t.IsSequence()) {
          // Several types may take the part: the template is built for each.
          std::vector<std::string> types;
          each_item(t, join(pp, "type"), "agent types", [&](const YAML::Node& k, const std::string& kp) {
            if (const auto type = text(k, kp)) types.push_back(*type);
          });
          if (types.empty()) {
            error(t, join(pp, "type"), "expected at least one agent type, found an empty list");
          } else {
            participant.type = types.front();
            participant.alternatives.assign(types.begin() + 1, types.end());
          }
        } else {
          participant.type = text(t, join(pp, "type")).value_or("");
        }
      }
      if (const YAML::Node a = field(p, pp, "start", true, "expected a pose [x, y, theta]"); a.IsDefined())
        participant.start = pose(a, join(pp, "start")).value_or(Pose2{});
      if (const YAML::Node g = field(p, pp, "goal", true, "expected a pose [x, y, theta]"); g.IsDefined())
        participant.goal = pose(g, join(pp, "goal")).value_or(Pose2{});
      spec.participants.push_back(std::move(participant));
    });
  }
  s.templates.push_back(std::move(spec));
}

void ScenarioReader::read_placement(const YAML::Node& node, const std::string& path, scenario::Scenario& s) {
  templates::Placement placement;
  if (expect_map(node, path, {"template", "pose", "auto"})) {
    if (const YAML::Node t = field(node, path, "template", true, "expected a template name"); t.IsDefined())
      placement.template_name = text(t, join(path, "template")).value_or("");
    if (const YAML::Node p = node["pose"]; p.IsDefined())
      placement.pose = pose(p, join(path, "pose")).value_or(Pose2{});
    if (const YAML::Node a = node["auto"]; a.IsDefined()) {
      templates::AutoPlacement automatic;
      const std::string ap = join(path, "auto");
      if (expect_map(a, ap, {"count", "between"})) {
        if (const YAML::Node c = field(a, ap, "count", true, "expected how many placements"); c.IsDefined())
          automatic.count = integer(c, join(ap, "count")).value_or(1);
        if (const YAML::Node b = field(a, ap, "between", true, "expected [from_kind, to_kind]"); b.IsDefined()) {
          const std::string bp = join(ap, "between");
          remember(bp, b);
          if (!b.IsSequence() || b.size() != 2) {
            error(b, bp, "expected two terrain kinds [from, to], found " + describe(b));
          } else {
            automatic.between = {text(b[0], index(bp, 0)).value_or(""), text(b[1], index(bp, 1)).value_or("")};
          }
        }
      }
      placement.automatic = automatic;
    }
    if (!node["pose"].IsDefined() && !node["auto"].IsDefined())
      error(node, path, "missing key 'pose' (or 'auto' for automatic placement)");
  }
  s.placements.push_back(std::move(placement));
}

void ScenarioReader::read_planner(const YAML::Node& node, scenario::PlannerSettings& p) {
  remember("planner", node);
  if (!node.IsDefined() || node.IsNull()) return;
  if (!expect_map(node, "planner",
                  {"samples", "k", "template_samples", "resolution", "search", "smoothing", "improvement", "detours",
                   "insertion"}))
    return;
  if (const YAML::Node v = node["samples"]; v.IsDefined())
    p.prm.samples = integer(v, "planner.samples").value_or(p.prm.samples);
  if (const YAML::Node v = node["k"]; v.IsDefined()) p.prm.k = integer(v, "planner.k").value_or(p.prm.k);
  if (const YAML::Node v = node["template_samples"]; v.IsDefined())
    p.templates.template_samples = integer(v, "planner.template_samples").value_or(p.templates.template_samples);
  if (const YAML::Node v = node["resolution"]; v.IsDefined())
    p.prm.resolution = number(v, "planner.resolution").value_or(p.prm.resolution);
  if (const YAML::Node v = node["search"]; v.IsDefined())
    p.search = either<graph::SearchAlgorithm>(v, "planner.search", {"astar", graph::SearchAlgorithm::astar},
                                              {"dijkstra", graph::SearchAlgorithm::dijkstra})
                   .value_or(p.search);
  if (const YAML::Node v = node["smoothing"]; v.IsDefined())
    p.smoothing = boolean(v, "planner.smoothing").value_or(p.smoothing);
  if (const YAML::Node v = node["detours"]; v.IsDefined())
    p.detours = boolean(v, "planner.detours").value_or(p.detours);
  if (const YAML::Node v = node["insertion"]; v.IsDefined())
    p.insertion = either<scenario::Insertion>(v, "planner.insertion", {"regret", scenario::Insertion::regret},
                                              {"order", scenario::Insertion::order})
                      .value_or(p.insertion);
  if (const YAML::Node v = node["improvement"]; v.IsDefined() && expect_map(v, "planner.improvement", {"iterations"}))
    if (const YAML::Node n = v["iterations"]; n.IsDefined())
      p.improvement_iterations = integer(n, "planner.improvement.iterations").value_or(p.improvement_iterations);
}

scenario::Scenario ScenarioReader::read(const YAML::Node& root) {
  scenario::Scenario s;
  if (!expect_map(
          root, "",
          {"version", "name", "seed", "world", "agent_types", "robots", "templates", "placements", "tasks", "planner"}))
    return s;
  read_version(root);
  if (const YAML::Node n = root["name"]; n.IsDefined()) s.name = text(n, "name").value_or("");
  if (const YAML::Node n = root["seed"]; n.IsDefined()) {
    remember("seed", n);
    std::uint64_t seed;
    if (!detail::is_plain_scalar(n))
      error(n, "seed", "expected a non-negative integer, found " + describe(n));
    else if (const auto parsed = detail::parse_uint64(n.Scalar(), seed); !parsed.ok)
      error(n, "seed", parsed.why);
    else
      s.seed = seed;
  }
  if (const YAML::Node w = field(root, "", "world", true, "expected {bounds, default_terrain, ...}"); w.IsDefined())
    read_world(w, s.world);
  // A world alone, where one is asked for: no fleet to read.
  const bool fleet = !world_only_ || root["agent_types"].IsDefined() || root["robots"].IsDefined();
  world_alone_ = !fleet;
  const YAML::Node types = field(root, "", "agent_types", fleet, "expected a mapping of agent types by name");
  each_entry(
      types, "agent_types", "agent types",
      [&](const std::string& name, const YAML::Node& n, const std::string& p) { read_agent_type(name, n, p, s); });
  const YAML::Node robots = field(root, "", "robots", fleet, "expected a list of {name, type, start}");
  each_item(robots, "robots", "robots", [&](const YAML::Node& r, const std::string& path) {
    scenario::Robot robot;
    if (expect_map(r, path, {"name", "type", "start"})) {
      if (const YAML::Node n = field(r, path, "name", true, "expected a robot name"); n.IsDefined())
        robot.name = text(n, join(path, "name")).value_or("");
      if (const YAML::Node t = field(r, path, "type", true, "expected an agent type"); t.IsDefined())
        robot.type = text(t, join(path, "type")).value_or("");
      if (const YAML::Node a = field(r, path, "start", true, "expected a pose [x, y, theta]"); a.IsDefined())
        robot.start = pose(a, join(path, "start")).value_or(Pose2{});
    }
    s.robots.push_back(std::move(robot));
  });
  each_entry(root["templates"], "templates", "templates",
             [&](const std::string& name, const YAML::Node& n, const std::string& p) { read_template(name, n, p, s); });
  each_item(root["placements"], "placements", "placements",
            [&](const YAML::Node& n, const std::string& p) { read_placement(n, p, s); });
  each_item(root["tasks"], "tasks", "tasks", [&](const YAML::Node& t, const std::string& path) {
    scenario::Task task;
    if (expect_map(t, path, {"name", "start", "goal", "radius", "release"})) {
      if (const YAML::Node n = field(t, path, "name", true, "expected a task name"); n.IsDefined())
        task.name = text(n, join(path, "name")).value_or("");
      if (const YAML::Node a = field(t, path, "start", true, "expected a point [x, y]"); a.IsDefined())
        task.start = point(a, join(path, "start")).value_or(Point2::Zero());
      if (const YAML::Node g = field(t, path, "goal", true, "expected a point [x, y]"); g.IsDefined())
        task.goal = point(g, join(path, "goal")).value_or(Point2::Zero());
      if (const YAML::Node r = t["radius"]; r.IsDefined()) task.radius = number(r, join(path, "radius")).value_or(1.0);
      if (const YAML::Node r = t["release"]; r.IsDefined())
        task.release = number(r, join(path, "release")).value_or(0.0);
    }
    s.tasks.push_back(std::move(task));
  });
  read_planner(root["planner"], s.planner);
  return s;
}

}  // namespace itplan::io::detail
