// The version-1 scenario reader. Three passes: the document's shape (nesting,
// size, duplicate keys), typed values into the model (every problem collected,
// not only the first), then scenario::check_scenario for the rules that do not
// depend on the file, whose key paths are mapped back to file positions.
#include <itplan/io/ScenarioLoader.hpp>

#include <itplan/core/Numbers.hpp>

#include "detail/Utf8.hpp"
#include "detail/YamlPrescan.hpp"
#include "detail/YamlValues.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace itplan::io {
namespace {

using detail::describe;
using geometry::Point2;
using geometry::Pose2;
using scenario::Severity;
using Keys = std::vector<std::string_view>;

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

class Reader {
 public:
  Reader(std::string file, std::size_t text_size, bool strict, bool world_only = false)
      : file_(file), strict_(strict), world_only_(world_only), node_budget_(text_size + 64), source_(std::move(file)) {}

  const SourceMap& source() const { return source_; }
  bool world_alone() const { return world_alone_; }

  std::vector<Diagnostic>& diagnostics() { return out_; }
  bool has_errors() const {
    return std::any_of(out_.begin(), out_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; });
  }

  void report(Severity severity, const YAML::Mark& mark, std::string path, std::string message) {
    if (strict_) severity = Severity::error;
    out_.push_back({severity, file_, std::max(1, mark.line + 1), std::max(1, mark.column + 1), std::move(path),
                    std::move(message)});
  }
  void error(const YAML::Node& node, std::string path, std::string message) {
    failed_.push_back(path);
    report(Severity::error, node.Mark(), std::move(path), std::move(message));
  }

  // After values failed to load, pass 3 still runs, but what it finds about a
  // value that failed (and holds a default) would be noise: it is dropped.
  bool world_unusable() const {
    return std::any_of(failed_.begin(), failed_.end(), [](const std::string& f) {
      return f == "world" || f.starts_with("world.bounds") || f.starts_with("world.default_terrain");
    });
  }
  bool trustworthy(const scenario::Problem& problem) const {
    const bool geometry_failed = std::any_of(failed_.begin(), failed_.end(), [](const std::string& f) {
      return f.starts_with("world") || f.starts_with("agent_types");
    });
    if (geometry_failed && problem.path.starts_with("robots[") && problem.path.ends_with(".start")) return false;
    const std::string p = field_of(problem.path);
    return std::none_of(failed_.begin(), failed_.end(), [&](const std::string& failed) {
      const std::string f = field_of(failed);
      return within(p, f) || within(f, p);
    });
  }

  // The key a path names, without list indices below it: a polygon's point
  // "world.obstacles[0].polygon[2][1]" -> "world.obstacles[0].polygon".
  static std::string field_of(std::string path) {
    while (!path.empty() && path.back() == ']') path.erase(path.rfind('['));
    return path;
  }
  static bool within(const std::string& path, const std::string& ancestor) {
    if (ancestor.empty()) return true;
    return path.starts_with(ancestor) &&
           (path.size() == ancestor.size() || path[ancestor.size()] == '.' || path[ancestor.size()] == '[');
  }

  // Pass 1: nesting depth, total size (aliases can expand a short file without
  // bound) and duplicate keys, which yaml-cpp accepts silently.
  bool check_shape(const YAML::Node& node, const std::string& path, int depth) {
    if (--node_budget_ < 0) {
      error(node, path, "the document expands to more nodes than its size allows (aliases?)");
      return false;
    }
    if (depth > kMaxNesting) {
      error(node, path.substr(0, 60) + (path.size() > 60 ? "..." : ""),
            "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
      return false;
    }
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : node)
        if (!check_shape(item, index(path, i++), depth + 1)) return false;
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Mark> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) {
          error(kv.first, path, "expected a key that is a plain name, found " + describe(kv.first));
          continue;
        }
        const std::string& key = kv.first.Scalar();
        const auto [first, fresh] = seen.emplace(key, kv.first.Mark());
        if (!fresh) {
          error(kv.first, join(path, key),
                "duplicate key '" + key + "' (first given at line " + std::to_string(first->second.line + 1) +
                    ", column " + std::to_string(first->second.column + 1) + ")");
        }
        if (!check_shape(kv.second, join(path, key), depth + 1)) return false;
      }
    }
    return true;
  }

  scenario::Scenario read(const YAML::Node& root);

 private:
  // A mapping with the given keys: records where each is, warns of unknown
  // ones (naming the closest known key). False when not a mapping.
  bool expect_map(const YAML::Node& node, const std::string& path, const Keys& keys) {
    remember(path, node);
    if (!node.IsMap()) {
      error(node, path, "expected a mapping, found " + describe(node));
      return false;
    }
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;
      const std::string& key = kv.first.Scalar();
      remember(join(path, key), kv.second);
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      const std::string near = detail::closest(key, keys);
      report(Severity::warning, kv.first.Mark(), join(path, key),
             "unknown key '" + key + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    return true;
  }

  YAML::Node field(const YAML::Node& map, const std::string& path, const char* key, bool required,
                   const char* expected) {
    YAML::Node value = map[key];
    if (!value.IsDefined() && required) error(map, path, std::string("missing key '") + key + "' (" + expected + ")");
    return value;
  }

  // Missing keys give invalid nodes, whose Mark() throws.
  void remember(const std::string& path, const YAML::Node& node) {
    if (node.IsDefined()) source_.add(path, node.Mark().line + 1, node.Mark().column + 1);
  }

  std::optional<double> number(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    if (!detail::is_plain_scalar(node)) {
      error(node, path, "expected a number, found " + describe(node));
      return std::nullopt;
    }
    double value;
    if (const auto parsed = detail::parse_double(node.Scalar(), value); !parsed.ok) {
      error(node, path, parsed.why);
      return std::nullopt;
    }
    return value;
  }

  std::optional<long> integer(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    std::int64_t value;
    if (!detail::is_plain_scalar(node)) {
      error(node, path, "expected an integer, found " + describe(node));
      return std::nullopt;
    }
    if (const auto parsed = detail::parse_int64(node.Scalar(), value); !parsed.ok) {
      error(node, path, parsed.why);
      return std::nullopt;
    }
    return static_cast<long>(value);
  }

  std::optional<bool> boolean(const YAML::Node& node, const std::string& path) {
    const auto word = text(node, path);
    if (word == "true") return true;
    if (word == "false") return false;
    if (word) error(node, path, "expected true or false, found '" + *word + "'");
    return std::nullopt;
  }

  // One of two words, each naming a value.
  template <class T>
  std::optional<T> either(const YAML::Node& node, const std::string& path, std::pair<const char*, T> a,
                          std::pair<const char*, T> b) {
    const auto word = text(node, path);
    if (word == a.first) return a.second;
    if (word == b.first) return b.second;
    if (word) error(node, path, std::string("expected '") + a.first + "' or '" + b.first + "', found '" + *word + "'");
    return std::nullopt;
  }

  std::optional<std::string> text(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    if (!node.IsScalar() || node.IsNull()) {
      error(node, path, "expected a name, found " + describe(node));
      return std::nullopt;
    }
    return node.Scalar();
  }

  // A fixed-length list of numbers: `what` names it in messages.
  std::optional<std::vector<double>> numbers(const YAML::Node& node, const std::string& path, std::size_t count,
                                             const char* what) {
    remember(path, node);
    if (!node.IsSequence() || node.size() != count) {
      error(node, path,
            std::string("expected ") + what + " (" + std::to_string(count) + " numbers), found " + describe(node));
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = number(node[i], index(path, i));
      ok = ok && v.has_value();
      out.push_back(v.value_or(0.0));
    }
    return ok ? std::optional(out) : std::nullopt;
  }

  std::optional<Pose2> pose(const YAML::Node& node, const std::string& path) {
    const auto v = numbers(node, path, 3, "a pose [x, y, theta]");
    // A heading past a full turn is almost always degrees typed for radians.
    if (v && std::abs((*v)[2]) > 2 * std::numbers::pi) {
      const std::string heading = core::number_text((*v)[2]);
      report(Severity::warning, node[2].Mark(), path,
             "heading " + heading + " is more than a full turn: headings are in radians (" + heading +
                 " degrees would be " + core::number_text((*v)[2] * std::numbers::pi / 180) + ")");
    }
    return v ? std::optional(Pose2{(*v)[0], (*v)[1], (*v)[2]}) : std::nullopt;
  }

  std::optional<Point2> point(const YAML::Node& node, const std::string& path) {
    const auto v = numbers(node, path, 2, "a point [x, y]");
    return v ? std::optional(Point2((*v)[0], (*v)[1])) : std::nullopt;
  }

  std::optional<geometry::Polygon> polygon(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    if (!node.IsSequence()) {
      error(node, path, "expected a polygon (a list of [x, y] points), found " + describe(node));
      return std::nullopt;
    }
    geometry::Polygon out;
    bool ok = true;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const auto p = point(node[i], index(path, i));
      ok = ok && p.has_value();
      if (p) out.push_back(*p);
    }
    return ok ? std::optional(out) : std::nullopt;
  }

  template <class F>
  void each_item(const YAML::Node& node, const std::string& path, const char* what, F&& f) {
    remember(path, node);
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsSequence()) {
      error(node, path, std::string("expected a list of ") + what + ", found " + describe(node));
      return;
    }
    for (std::size_t i = 0; i < node.size(); ++i) f(node[i], index(path, i));
  }

  template <class F>
  void each_entry(const YAML::Node& node, const std::string& path, const char* what, F&& f) {
    remember(path, node);
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) {
      error(node, path, std::string("expected a mapping of ") + what + " by name, found " + describe(node));
      return;
    }
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;
      const std::string entry_path = join(path, kv.first.Scalar());
      source_.add(entry_path, kv.first.Mark().line + 1, kv.first.Mark().column + 1, true);  // at the name
      f(kv.first.Scalar(), kv.second, entry_path);
    }
  }

  void read_version(const YAML::Node& root);
  void read_world(const YAML::Node& node, geometry::World& world);
  void read_agent_type(const std::string& name, const YAML::Node& node, const std::string& path, scenario::Scenario& s);
  void read_footprint(const YAML::Node& node, const std::string& path, geometry::Footprint& out);
  void read_kinematics(const YAML::Node& node, const std::string& path, geometry::AgentType& type);
  void read_template(const std::string& name, const YAML::Node& node, const std::string& path, scenario::Scenario& s);
  void read_placement(const YAML::Node& node, const std::string& path, scenario::Scenario& s);
  void read_planner(const YAML::Node& node, scenario::PlannerSettings& p);

  std::string file_;
  bool strict_;
  bool world_only_;
  bool world_alone_ = false;  // read as a world without a fleet (LoadOptions::world_only)
  std::vector<std::string> failed_;
  long node_budget_;
  std::vector<Diagnostic> out_;
  SourceMap source_;
};

void Reader::read_version(const YAML::Node& root) {
  const YAML::Node v = field(root, "", "version", true, "expected 'version: 1'");
  if (!v.IsDefined()) return;
  if (const auto n = integer(v, "version"); n && *n != 1)
    error(v, "version", "unsupported version " + std::to_string(*n) + "; this itplan reads version 1");
}

void Reader::read_world(const YAML::Node& node, geometry::World& world) {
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

void Reader::read_footprint(const YAML::Node& node, const std::string& path, geometry::Footprint& out) {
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

void Reader::read_kinematics(const YAML::Node& node, const std::string& path, geometry::AgentType& type) {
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

void Reader::read_agent_type(const std::string& name, const YAML::Node& node, const std::string& path,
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

void Reader::read_template(const std::string& name, const YAML::Node& node, const std::string& path,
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

void Reader::read_placement(const YAML::Node& node, const std::string& path, scenario::Scenario& s) {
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

void Reader::read_planner(const YAML::Node& node, scenario::PlannerSettings& p) {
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

scenario::Scenario Reader::read(const YAML::Node& root) {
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

int line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

[[noreturn]] void reject(const std::string& file, int line, const std::string& message) {
  throw InputError({Diagnostic{Severity::error, file, line, 1, "", message}});
}

void sort_by_position(std::vector<Diagnostic>& d) {
  std::stable_sort(d.begin(), d.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
}

}  // namespace

LoadedScenario load_scenario_text(std::string_view raw, const std::string& file_name, const LoadOptions& options) {
  if (raw.size() > kMaxScenarioBytes)
    reject(file_name, 1, "the file is larger than " + std::to_string(kMaxScenarioBytes >> 20) + " MiB");
  // Before the byte-order mark goes, so that columns count from the line's first byte.
  if (const auto bad = detail::first_invalid_utf8(raw)) {
    const std::size_t line_start = raw.rfind('\n', *bad == 0 ? 0 : *bad - 1);
    const std::size_t column = line_start == std::string_view::npos || *bad == 0 ? *bad + 1 : *bad - line_start;
    char found[8];
    std::snprintf(found, sizeof found, "0x%02X", static_cast<unsigned char>(raw[*bad]));
    throw InputError(
        {Diagnostic{Severity::error, file_name, line_of(raw, *bad), static_cast<int>(column), "",
                    std::string("expected UTF-8 text, found the byte ") + found + " (save the file as UTF-8)"}});
  }
  if (raw.substr(0, 3) == "\xEF\xBB\xBF") raw.remove_prefix(3);  // UTF-8 byte-order mark
  if (const auto nul = raw.find('\0'); nul != std::string_view::npos)
    reject(file_name, line_of(raw, nul), "the file contains a NUL byte; expected YAML text");
  std::string text;
  text.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!(raw[i] == '\r' && i + 1 < raw.size() && raw[i + 1] == '\n')) text.push_back(raw[i]);

  Reader reader(file_name, text.size(), options.strict, options.world_only);
  std::vector<YAML::Node> documents;
  try {
    const detail::PrescanResult scan = detail::prescan_yaml(text);
    if (scan.runaway) {
      reader.report(Severity::error, scan.runaway_mark, "",
                    "invalid YAML: the parser produced more nodes than the text holds (malformed input)");
      throw InputError(reader.diagnostics());
    }
    if (scan.documents > 1) reject(file_name, 1, "expected one YAML document, found " + std::to_string(scan.documents));
    documents = YAML::LoadAll(text);
  } catch (const YAML::DeepRecursion& e) {
    reader.report(Severity::error, e.mark, "",
                  "nesting deeper than " + std::to_string(kMaxNesting) + " levels (the parser stopped at " +
                      std::to_string(e.depth()) + ")");
    throw InputError(reader.diagnostics());
  } catch (const YAML::Exception& e) {
    reader.report(Severity::error, e.mark, "", "invalid YAML: " + e.msg);
    throw InputError(reader.diagnostics());
  }
  if (documents.empty() || documents[0].IsNull())
    reject(file_name, 1, "the file is empty; expected a mapping that starts with 'version: 1'");

  const YAML::Node& root = documents[0];
  if (!reader.check_shape(root, "", 0)) {
    sort_by_position(reader.diagnostics());
    throw InputError(reader.diagnostics());
  }
  LoadedScenario loaded;
  loaded.scenario = reader.read(root);
  if (!reader.world_unusable()) {
    scenario::ScenarioCheck check = scenario::check_scenario(loaded.scenario);
    for (auto& p : check.problems) {
      if (!reader.trustworthy(p)) continue;
      // A world alone has no fleet and no tasks by design.
      if (reader.world_alone() && (p.path == "agent_types" || p.path == "robots" || p.path == "tasks")) continue;
      const auto [line, column] = reader.source().position(p.path);
      YAML::Mark mark;
      mark.line = line - 1;
      mark.column = column - 1;
      reader.report(p.severity, mark, std::move(p.path), std::move(p.message));
    }
    loaded.free_spaces = std::move(check.free_spaces);
  }
  sort_by_position(reader.diagnostics());
  if (reader.has_errors())
    throw InputError(reader.diagnostics(), std::make_shared<const scenario::Scenario>(loaded.scenario));
  loaded.warnings = std::move(reader.diagnostics());
  loaded.source = reader.source();
  return loaded;
}

LoadedScenario load_scenario_file(const std::filesystem::path& file, const LoadOptions& options) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) reject(name, 1, kNoSuchFile);
  if (std::filesystem::is_directory(status)) reject(name, 1, "cannot read the file: it is a directory");
  if (!std::filesystem::is_regular_file(status)) reject(name, 1, "cannot read the file: not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) reject(name, 1, "cannot read the file: " + ec.message());
  if (size > kMaxScenarioBytes)
    reject(name, 1, "the file is larger than " + std::to_string(kMaxScenarioBytes >> 20) + " MiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) reject(name, 1, std::string("cannot read the file: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  return load_scenario_text(content.str(), name, options);
}

}  // namespace itplan::io
