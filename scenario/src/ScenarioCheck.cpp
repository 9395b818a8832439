#include <itplan/core/Numbers.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/PolygonCheck.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

namespace itplan::scenario {
namespace {

using geometry::AgentType;
using geometry::Point2;
using geometry::Polygon;

constexpr std::size_t kMaxParticipants = 16;
constexpr std::size_t kMaxTemplateVariants = 64;
// Poses tried around a task's point before saying no type can stand near it:
// the point at evenly spread headings (as the planner tries first), then
// points of the disc on a sunflower spiral, each at those headings.
constexpr int kTaskHeadings = 8;
constexpr int kTaskDiscPoints = 64;
// A point nobody can stand near costs every try; past this many such points
// the rest are left to the planner (which says so per task), so that a file
// of thousands of them still loads in seconds.
constexpr int kMaxUnreachablePoints = 100;

std::string num(double v) {
  std::ostringstream s = core::text_stream();
  s.precision(10);
  s << v;
  return s.str();
}

std::string point_text(const Point2& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ")"; }

std::string pose_text(const geometry::Pose2& p) { return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.theta) + "]"; }

std::string list_text(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

class Checker {
 public:
  explicit Checker(const Scenario& s) : s_(s), kinds_(s.world.kinds()) {}

  ScenarioCheck run() {
    check_world();
    check_agent_types();
    // Free space needs the world and every type's terrain and footprint; a bad
    // speed, say, does not stop the robots' starts from being checked.
    if (geometry_errors_ == 0) {
      for (const auto& type : s_.agent_types) out_.free_spaces.emplace_back(s_.world, type);
    }
    check_robots();
    check_templates();
    check_placements();
    check_tasks(s_.tasks);
    check_planner();
    return std::move(out_);
  }

  // For a scenario that passed run(): only `tasks`, at key paths "tasks[i]...",
  // their points checked against `spaces` when given.
  std::vector<Problem> run_tasks(const std::vector<Task>& tasks, const std::vector<geometry::FreeSpace>* spaces) {
    borrowed_spaces_ = spaces;
    check_tasks(tasks);
    return std::move(out_.problems);
  }

 private:
  std::size_t errors() const {
    return std::count_if(out_.problems.begin(), out_.problems.end(),
                         [](const Problem& p) { return p.severity == Severity::error; });
  }
  void error(std::string path, std::string message) {
    if (is_geometry_path(path)) ++geometry_errors_;
    out_.problems.push_back({Severity::error, std::move(path), std::move(message)});
  }
  void warning(std::string path, std::string message) {
    out_.problems.push_back({Severity::warning, std::move(path), std::move(message)});
  }

  // Problems that leave free space unbuildable: the world's, and each agent
  // type's existence, name, terrain and footprint.
  static bool is_geometry_path(const std::string& path) {
    if (path.starts_with("world")) return true;
    if (!path.starts_with("agent_types")) return false;
    const std::size_t field = path.find('.', std::string_view("agent_types.").size());
    if (field == std::string::npos) return true;
    const std::string_view rest = std::string_view(path).substr(field + 1);
    return rest.starts_with("terrain") || rest.starts_with("footprint");
  }

  bool known_kind(const std::string& kind) const {
    return std::find(kinds_.begin(), kinds_.end(), kind) != kinds_.end();
  }

  void check_positive(const std::string& path, double value, const char* what) {
    if (!(value > 0.0) || !std::isfinite(value))
      error(path, std::string("expected a positive ") + what + ", found " + num(value));
  }

  // Not so small that checking an arc takes steps without end (a footprint
  // point travels 1 + reach / radius metres per metre driven), nor larger
  // than the world (no turn would fit).
  void check_turning_radius(const std::string& path, const geometry::AgentType& t) {
    const double r = t.kinematics.turning_radius;
    const double least = 0.01 * geometry::bounding_radius(t.footprint);
    const geometry::Bounds& b = s_.world.bounds;
    const double most = std::hypot(b.xmax - b.xmin, b.ymax - b.ymin);
    if (!(r >= least) || !std::isfinite(r))
      error(path, "expected a turning radius of at least " + num(least) +
                      " m (a hundredth of the footprint's bounding radius), found " + num(r));
    else if (std::isfinite(most) && r > most)
      error(path,
            "expected a turning radius no larger than the world's diagonal (" + num(most) + " m), found " + num(r));
  }

  void check_polygon_in_world(const std::string& path, const Polygon& polygon) {
    if (polygon.size() > ScenarioLimits::max_polygon_points) {
      error(path, "a polygon may have at most " + std::to_string(ScenarioLimits::max_polygon_points) +
                      " points, found " + std::to_string(polygon.size()));
      return;
    }
    if (const auto problem = geometry::check_polygon(polygon)) {
      error(path + "[" + std::to_string(problem->point) + "]", problem->message);
      return;
    }
    const auto& b = s_.world.bounds;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      if (!b.contains(polygon[k])) {
        error(path + "[" + std::to_string(k) + "]", "point " + point_text(polygon[k]) +
                                                        " lies outside the world bounds [" + num(b.xmin) + ", " +
                                                        num(b.ymin) + ", " + num(b.xmax) + ", " + num(b.ymax) + "]");
        return;
      }
    }
  }

  void check_world() {
    const auto& b = s_.world.bounds;
    const double m = ScenarioLimits::max_coordinate;
    if (!(b.xmin < b.xmax) || !(b.ymin < b.ymax)) {
      error("world.bounds", "expected xmin < xmax and ymin < ymax, found [" + num(b.xmin) + ", " + num(b.ymin) + ", " +
                                num(b.xmax) + ", " + num(b.ymax) + "]");
      bounds_ok_ = false;
    } else if (std::max({std::abs(b.xmin), std::abs(b.ymin), std::abs(b.xmax), std::abs(b.ymax)}) > m) {
      error("world.bounds", "coordinates must lie within ±" + num(m) + " m");
      bounds_ok_ = false;
    }
    if (s_.world.default_terrain.empty()) error("world.default_terrain", "expected a terrain kind");
    if (!bounds_ok_) return;
    for (std::size_t i = 0; i < s_.world.terrain.size(); ++i) {
      const auto& r = s_.world.terrain[i];
      const std::string path = "world.terrain[" + std::to_string(i) + "]";
      if (r.kind.empty()) error(path + ".kind", "expected a terrain kind");
      check_polygon_in_world(path + ".polygon", r.polygon);
      for (std::size_t j = 0; j < r.holes.size(); ++j)
        check_polygon_in_world(path + ".holes[" + std::to_string(j) + "]", r.holes[j]);
    }
    for (std::size_t i = 0; i < s_.world.obstacles.size(); ++i)
      check_polygon_in_world("world.obstacles[" + std::to_string(i) + "].polygon", s_.world.obstacles[i].polygon);
  }

  void check_footprint(const std::string& path, const geometry::Footprint& footprint) {
    if (const auto* box = std::get_if<geometry::BoxFootprint>(&footprint)) {
      if (!(box->length > 0.0) || !(box->width > 0.0))
        error(path + ".box",
              "expected a positive length and width, found [" + num(box->length) + ", " + num(box->width) + "]");
    } else if (const auto* circle = std::get_if<geometry::CircleFootprint>(&footprint)) {
      check_positive(path + ".circle", circle->radius, "radius");
    } else {
      const auto& poly = std::get<geometry::PolygonFootprint>(footprint).points;
      if (poly.size() > geometry::kMaxFootprintPoints) {
        error(path + ".polygon", "a footprint may have at most " + std::to_string(geometry::kMaxFootprintPoints) +
                                     " points, found " + std::to_string(poly.size()));
      } else if (const auto problem = geometry::check_polygon(poly)) {
        error(path + ".polygon[" + std::to_string(problem->point) + "]", problem->message);
      } else if (!geometry::is_convex(poly)) {
        error(path + ".polygon", "expected a convex polygon, found a concave one");
      }
    }
    if (bounds_ok_ && geometry_errors_ == 0) {
      const auto& b = s_.world.bounds;
      if (2.0 * geometry::bounding_radius(footprint) > std::hypot(b.width(), b.height()))
        warning(path, "the footprint is larger than the world");
    }
  }

  void check_agent_types() {
    if (s_.agent_types.empty()) error("agent_types", "expected at least one agent type");
    std::set<std::string> seen;
    for (const auto& t : s_.agent_types) {
      const std::string path = "agent_types." + t.name;
      if (t.name.empty()) error("agent_types", "an agent type needs a name");
      if (!seen.insert(t.name).second) error(path, "agent type '" + t.name + "' is defined twice");
      if (t.terrain.empty()) error(path + ".terrain", "expected at least one terrain kind");
      for (std::size_t j = 0; j < t.terrain.size(); ++j) {
        if (!known_kind(t.terrain[j]))
          error(path + ".terrain[" + std::to_string(j) + "]",
                "unknown terrain kind '" + t.terrain[j] + "'; the world has: " + list_text(kinds_));
      }
      check_footprint(path + ".footprint", t.footprint);
      check_positive(path + ".speed", t.speed, "speed");
      check_positive(path + ".angular_speed", t.angular_speed, "angular speed");
      if (!t.holonomic()) check_turning_radius(path + ".kinematics.turning_radius", t);
    }
  }

  const geometry::FreeSpace* free_space(const std::string& type_name) const {
    for (const auto& f : out_.free_spaces)
      if (f.agent_type().name == type_name) return &f;
    return nullptr;
  }

  std::string type_names() const {
    std::vector<std::string> names;
    for (const auto& t : s_.agent_types) names.push_back(t.name);
    return list_text(names);
  }

  void check_robots() {
    if (s_.robots.empty()) error("robots", "expected at least one robot");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < s_.robots.size(); ++i) {
      const auto& r = s_.robots[i];
      const std::string path = "robots[" + std::to_string(i) + "]";
      if (r.name.empty())
        error(path + ".name", "expected a robot name");
      else if (!seen.insert(r.name).second)
        error(path + ".name", "robot '" + r.name + "' is defined twice");
      if (!s_.find_agent_type(r.type)) {
        error(path + ".type", "unknown agent type '" + r.type + "'; defined: " + type_names());
        continue;
      }
      if (const auto* space = free_space(r.type); space && !space->is_valid(r.start)) {
        error(path + ".start", "start " + pose_text(r.start) + " is invalid for agent type '" + r.type +
                                   "': " + space->explain(r.start));
      }
    }
    check_robots_apart();
  }

  // Robots stand at their starts together at time 0, kept apart by the
  // schedule's clearance (at most the resolution). Sorted by x, each robot is
  // compared only with those whose bounding circles could come that close.
  void check_robots_apart() {
    if (out_.free_spaces.empty()) return;
    struct Standing {
      std::size_t robot;
      const geometry::Footprint* footprint;
      double radius;
    };
    std::vector<Standing> standing;
    double widest = 0.0;
    for (std::size_t i = 0; i < s_.robots.size(); ++i) {
      const AgentType* type = s_.find_agent_type(s_.robots[i].type);
      if (!type) continue;
      standing.push_back({i, &type->footprint, geometry::bounding_radius(type->footprint)});
      widest = std::max(widest, standing.back().radius);
    }
    const double clearance = s_.planner.prm.resolution;
    std::sort(standing.begin(), standing.end(), [&](const Standing& a, const Standing& b) {
      return std::tie(s_.robots[a.robot].start.x, a.robot) < std::tie(s_.robots[b.robot].start.x, b.robot);
    });
    struct Close {
      std::size_t later, earlier;  // in the file
      double distance;
    };
    std::vector<Close> close;
    for (std::size_t j = 0; j < standing.size(); ++j) {
      const Standing& b = standing[j];
      const geometry::Pose2& pb = s_.robots[b.robot].start;
      for (std::size_t i = j; i-- > 0;) {
        const Standing& a = standing[i];
        const geometry::Pose2& pa = s_.robots[a.robot].start;
        if (pb.x - pa.x > b.radius + widest + clearance) break;
        if (std::hypot(pb.x - pa.x, pb.y - pa.y) > a.radius + b.radius + clearance) continue;
        const double d = geometry::footprint_distance(*a.footprint, pa, *b.footprint, pb);
        if (d <= clearance) close.push_back({std::max(a.robot, b.robot), std::min(a.robot, b.robot), d});
      }
    }
    // One problem per robot, at the later of the two, naming the first it is too close to.
    std::sort(close.begin(), close.end(), [](const Close& x, const Close& y) {
      return std::tie(x.later, x.earlier) < std::tie(y.later, y.earlier);
    });
    close.erase(
        std::unique(close.begin(), close.end(), [](const Close& x, const Close& y) { return x.later == y.later; }),
        close.end());
    for (const auto& [later, earlier, d] : close) {
      const Robot& a = s_.robots[earlier];
      const Robot& b = s_.robots[later];
      const std::string path = "robots[" + std::to_string(later) + "].start";
      if (d <= 0.0)
        error(path, "robot '" + b.name + "' at " + pose_text(b.start) + " overlaps robot '" + a.name + "' (robots[" +
                        std::to_string(earlier) + "]) at " + pose_text(a.start) + ": robots must start apart");
      else
        error(path, "robot '" + b.name + "' at " + pose_text(b.start) + " starts " + num(d) + " m from robot '" +
                        a.name + "' (robots[" + std::to_string(earlier) + "]); robots need more than the resolution (" +
                        num(clearance) + " m) between them");
    }
  }

  void check_templates() {
    std::set<std::string> seen;
    for (const auto& t : s_.templates) {
      const std::string path = "templates." + t.name;
      if (!seen.insert(t.name).second) error(path, "template '" + t.name + "' is defined twice");
      if (!(t.handoff_cost >= 0.0) || !std::isfinite(t.handoff_cost))
        error(path + ".handoff_cost", "expected a hand-off cost of 0 or more, found " + num(t.handoff_cost));
      if (t.participants.size() < 2 || t.participants.size() > kMaxParticipants) {
        error(path + ".participants", "expected 2 to " + std::to_string(kMaxParticipants) + " participants, found " +
                                          std::to_string(t.participants.size()));
      }
      double variants = 1;
      for (std::size_t j = 0; j < t.participants.size(); ++j) {
        const auto& p = t.participants[j];
        const auto types = p.types();
        const std::string type_path = path + ".participants[" + std::to_string(j) + "].type";
        for (std::size_t k = 0; k < types.size(); ++k) {
          const std::string at = p.alternatives.empty() ? type_path : type_path + "[" + std::to_string(k) + "]";
          if (!s_.find_agent_type(types[k]))
            error(at, "unknown agent type '" + types[k] + "'; defined: " + type_names());
          else if (std::find(types.begin(), types.begin() + static_cast<std::ptrdiff_t>(k), types[k]) !=
                   types.begin() + static_cast<std::ptrdiff_t>(k))
            error(at, "agent type '" + types[k] + "' is listed twice");
        }
        variants *= static_cast<double>(types.size());
      }
      if (variants > kMaxTemplateVariants)
        error(path + ".participants", "the participants' type lists give " + num(variants) +
                                          " combinations; expected at most " + std::to_string(kMaxTemplateVariants) +
                                          " (each is a template built on its own)");
      // Both robots of a hand-off stand at their interaction poses at once,
      // kept apart by the schedule's clearance (at most the resolution):
      // whichever of their types take the parts.
      const double clearance = s_.planner.prm.resolution;
      for (std::size_t j = 0; j < t.participants.size(); ++j) {
        for (std::size_t k = 0; k < j; ++k) {
          if (const auto close = closest_types(t.participants[j], t.participants[k]); close && close->d <= clearance)
            error(path + ".participants[" + std::to_string(j) + "].goal",
                  "at their interaction poses participants " + std::to_string(k) + " (" + close->type_b + ") and " +
                      std::to_string(j) + " (" + close->type_a + ") are " + num(close->d) +
                      " m apart; robots handing over need more than the resolution (" + num(clearance) +
                      " m) between them");
        }
      }
    }
    warn_types_in_no_template();
  }

  struct Closest {
    std::string type_a, type_b;
    double d;
  };
  // The types of two parts that come closest at their interaction poses.
  std::optional<Closest> closest_types(const templates::Participant& a, const templates::Participant& b) const {
    std::optional<Closest> out;
    for (const auto& type_a : a.types())
      for (const auto& type_b : b.types()) {
        const auto* ta = s_.find_agent_type(type_a);
        const auto* tb = s_.find_agent_type(type_b);
        if (!ta || !tb) continue;
        const double d = geometry::footprint_distance(ta->footprint, a.goal, tb->footprint, b.goal);
        if (!out || d < out->d) out = Closest{type_a, type_b, d};
      }
    return out;
  }

  // A type no template names hands over nowhere: its robots carry a payload
  // only where they can drive the whole way. Said when there are templates,
  // for types that have robots, since it often means a template forgot one.
  void warn_types_in_no_template() {
    if (s_.templates.empty()) return;
    std::set<std::string> used;
    for (const auto& t : s_.templates)
      for (const auto& p : t.participants)
        for (const auto& type : p.types()) used.insert(type);
    for (const auto& type : s_.agent_types) {
      if (used.count(type.name)) continue;
      const bool staffed =
          std::any_of(s_.robots.begin(), s_.robots.end(), [&](const auto& r) { return r.type == type.name; });
      if (staffed)
        warning("agent_types." + type.name,
                "agent type '" + type.name + "' takes part in no template, so its robots never hand over (templates: " +
                    templates::templates_text(s_.templates) + "); list it in a participant's type, e.g. type: [" +
                    peer_on_same_terrain(type.name) + ", " + type.name + "]");
    }
  }

  // For the warning's example: a template's type that stands on the same
  // terrain as type `name`, else the first template's first type.
  std::string peer_on_same_terrain(const std::string& name) const {
    const auto* type = s_.find_agent_type(name);
    for (const auto& t : s_.templates)
      for (const auto& p : t.participants) {
        const auto* other = s_.find_agent_type(p.type);
        if (type && other && other->terrain == type->terrain) return p.type;
      }
    return s_.templates.front().participants.empty() ? "..." : s_.templates.front().participants.front().type;
  }

  void check_placements() {
    for (std::size_t i = 0; i < s_.placements.size(); ++i) {
      const auto& p = s_.placements[i];
      const std::string path = "placements[" + std::to_string(i) + "]";
      if (!s_.find_template(p.template_name)) {
        std::vector<std::string> names;
        for (const auto& t : s_.templates) names.push_back(t.name);
        error(path + ".template", "unknown template '" + p.template_name +
                                      "'; defined: " + (names.empty() ? std::string("none") : list_text(names)));
      }
      if (p.pose.has_value() == p.automatic.has_value()) {
        error(path, "expected exactly one of 'pose' and 'auto'");
        continue;
      }
      if (p.pose && bounds_ok_ && !s_.world.bounds.contains(p.pose->position()))
        error(path + ".pose", "pose " + pose_text(*p.pose) + " lies outside the world bounds");
      else if (p.pose)
        check_participants_stand(path + ".pose", *p.pose, p.template_name);
      if (p.automatic) {
        const auto& a = *p.automatic;
        if (a.count < 1 || a.count > ScenarioLimits::max_auto_count)
          error(path + ".auto.count", "expected a count from 1 to " + std::to_string(ScenarioLimits::max_auto_count) +
                                          ", found " + std::to_string(a.count));
        for (std::size_t j = 0; j < 2; ++j) {
          if (!known_kind(a.between[j]))
            error(path + ".auto.between[" + std::to_string(j) + "]",
                  "unknown terrain kind '" + a.between[j] + "'; the world has: " + list_text(kinds_));
        }
        if (a.between[0] == a.between[1])
          error(path + ".auto.between", "expected two different terrain kinds, found '" + a.between[0] + "' twice");
      }
    }
  }

  // A hand-off happens with every participant at its interaction pose: a
  // placement where one of them cannot stand there has no hand-off at all.
  void check_participants_stand(const std::string& path, const geometry::Pose2& at, const std::string& name) {
    const templates::TemplateSpec* spec = s_.find_template(name);
    if (!spec) return;
    for (std::size_t j = 0; j < spec->participants.size(); ++j) {
      const auto& part = spec->participants[j];
      const geometry::Pose2 pose = geometry::compose(at, part.goal);
      // Where one of a part's types cannot stand, another may hand over instead.
      const geometry::FreeSpace* refused = nullptr;
      bool stands = false;
      for (const auto& type : part.types()) {
        const geometry::FreeSpace* space = free_space(type);
        if (!space || space->is_valid(pose)) {
          stands = true;
          break;
        }
        if (!refused) refused = space;
      }
      if (stands || !refused) continue;
      error(path, "participant " + std::to_string(j) + " (" + part.type + ") of template '" + name +
                      "' would hand over at " + pose_text(pose) + ", where it cannot stand: " + refused->explain(pose));
      return;
    }
  }

  // Whether some agent type can stand within `radius` of `point`; if none can,
  // why not at the point itself, for each type.
  std::optional<std::string> why_nobody_stands_near(const Point2& point, double radius) const {
    const std::vector<geometry::FreeSpace>& spaces = borrowed_spaces_ ? *borrowed_spaces_ : out_.free_spaces;
    if (spaces.empty()) return std::nullopt;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (const auto& space : spaces) {
      for (int k = 0; k <= kTaskDiscPoints; ++k) {
        // k = 0 is the point itself; then a sunflower spiral over the disc.
        const double r = k == 0 ? 0.0 : radius * std::sqrt((k - 0.5) / kTaskDiscPoints);
        const double a = golden * k;
        for (int h = 0; h < kTaskHeadings; ++h) {
          const geometry::Pose2 pose{point.x() + r * std::cos(a), point.y() + r * std::sin(a),
                                     geometry::wrap_angle(2 * std::numbers::pi * h / kTaskHeadings)};
          if (space.is_valid(pose)) return std::nullopt;
        }
      }
    }
    std::string why;
    for (const auto& space : spaces)
      why += (why.empty() ? "" : "; ") + space.agent_type().name + ": " + space.explain({point.x(), point.y(), 0.0});
    return why;
  }

  void check_tasks(const std::vector<Task>& tasks) {
    if (tasks.empty()) warning("tasks", "the scenario has no tasks: there is nothing to plan");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto& t = tasks[i];
      const std::string path = "tasks[" + std::to_string(i) + "]";
      if (t.name.empty())
        error(path + ".name", "expected a task name");
      else if (!seen.insert(t.name).second)
        error(path + ".name", "task '" + t.name + "' is defined twice");
      else if (std::any_of(t.name.begin(), t.name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
        error(path + ".name", "expected a name without control characters (U+0000 to U+001F)");
      if (bounds_ok_) {
        if (!s_.world.bounds.contains(t.start))
          error(path + ".start", "point " + point_text(t.start) + " lies outside the world bounds");
        if (!s_.world.bounds.contains(t.goal))
          error(path + ".goal", "point " + point_text(t.goal) + " lies outside the world bounds");
      }
      check_positive(path + ".radius", t.radius, "radius");
      if (!(t.release >= 0.0) || !(t.release <= ScenarioLimits::max_time))
        error(path + ".release", "expected a release time from 0 to " + num(ScenarioLimits::max_time) +
                                     " seconds, found " + num(t.release));
      if (!bounds_ok_ || !(t.radius > 0.0) || !std::isfinite(t.radius)) continue;
      for (const bool at_start : {true, false}) {
        const Point2& p = at_start ? t.start : t.goal;
        if (!s_.world.bounds.contains(p) || unreachable_points_ >= kMaxUnreachablePoints) continue;
        if (const auto why = why_nobody_stands_near(p, t.radius); why && ++unreachable_points_)
          error(path + (at_start ? ".start" : ".goal"),
                "no agent type can stand within " + num(t.radius) + " m of " + point_text(p) + " (" + *why + ")");
      }
    }
  }

  void check_count(const std::string& path, long value, long limit) {
    if (value < 1 || value > limit)
      error(path, "expected a count from 1 to " + std::to_string(limit) + ", found " + std::to_string(value));
  }

  void check_planner() {
    const auto& p = s_.planner;
    check_count("planner.samples", p.prm.samples, ScenarioLimits::max_samples);
    check_count("planner.k", p.prm.k, ScenarioLimits::max_k);
    if (p.prm.samples >= 1 && p.prm.k >= 1 && p.prm.samples <= ScenarioLimits::max_samples &&
        p.prm.k <= ScenarioLimits::max_k && p.prm.samples * p.prm.k > ScenarioLimits::max_neighbour_slots)
      error("planner.k", "expected planner.samples x planner.k of at most " +
                             std::to_string(ScenarioLimits::max_neighbour_slots) +
                             " (each agent type's roadmap holds up to that many motions), found " +
                             std::to_string(p.prm.samples) + " x " + std::to_string(p.prm.k));
    check_count("planner.template_samples", p.templates.template_samples, ScenarioLimits::max_template_samples);
    if (p.improvement_iterations < 0 || p.improvement_iterations > ScenarioLimits::max_improvement_iterations)
      error("planner.improvement.iterations", "expected a count from 0 to " +
                                                  std::to_string(ScenarioLimits::max_improvement_iterations) +
                                                  ", found " + std::to_string(p.improvement_iterations));
    check_positive("planner.resolution", p.prm.resolution, "resolution");
    if (bounds_ok_ && p.prm.resolution > 0.0) {
      const auto& b = s_.world.bounds;
      const double steps = std::hypot(b.width(), b.height()) / p.prm.resolution;
      const AgentType* car = nullptr;
      for (const auto& t : s_.agent_types)
        if (!car && !t.holonomic()) car = &t;
      if (steps > ScenarioLimits::max_steps_per_edge)
        error("planner.resolution", "resolution " + num(p.prm.resolution) + " is too fine for the world: at most " +
                                        num(ScenarioLimits::max_steps_per_edge) +
                                        " steps across the bounds' diagonal are allowed");
      else if (car && steps > ScenarioLimits::max_car_steps_per_edge)
        error("planner.resolution",
              "resolution " + num(p.prm.resolution) + " is too fine for agent type '" + car->name + "' (" +
                  geometry::to_string(car->kinematics.model) +
                  "), whose paths are written one pose per resolution along its curves: at most " +
                  num(ScenarioLimits::max_car_steps_per_edge) + " steps across the bounds' diagonal, a resolution of " +
                  num(std::hypot(b.width(), b.height()) / ScenarioLimits::max_car_steps_per_edge) + " m or more");
    }
  }

  const Scenario& s_;
  std::vector<std::string> kinds_;
  ScenarioCheck out_;
  bool bounds_ok_ = true;
  std::size_t geometry_errors_ = 0;  // problems of the world, or a type's name, terrain or footprint
  int unreachable_points_ = 0;       // task points no type can stand near, found so far
  const std::vector<geometry::FreeSpace>* borrowed_spaces_ = nullptr;  // run_tasks: the caller's
};

}  // namespace

bool ScenarioCheck::ok() const {
  return std::none_of(problems.begin(), problems.end(), [](const Problem& p) { return p.severity == Severity::error; });
}

ScenarioCheck check_scenario(const Scenario& scenario) { return Checker(scenario).run(); }

std::vector<Problem> check_tasks(const Scenario& scenario, const std::vector<Task>& tasks,
                                 const std::vector<geometry::FreeSpace>* free_spaces) {
  return Checker(scenario).run_tasks(tasks, free_spaces);
}

namespace {
std::string joined(const std::vector<Problem>& problems) {
  std::string out = "invalid scenario:";
  for (const auto& p : problems)
    if (p.severity == Severity::error) out += "\n  " + p.path + ": " + p.message;
  return out;
}
}  // namespace

InvalidScenario::InvalidScenario(std::vector<Problem> problems)
    : InputError(joined(problems)), problems_(std::move(problems)) {}

}  // namespace itplan::scenario
