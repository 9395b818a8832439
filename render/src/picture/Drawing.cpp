// What a map draws of a plan: from the planner's result, or read from plan.json.
#include <itplan/io/PlanText.hpp>

#include <itplan/io/Diagnostic.hpp>
#include <itplan/render/Picture.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace itplan::render {
namespace {

// The value at `path` is wrong: located by the path in the text.
[[noreturn]] void reject(const std::string& text, const std::string& file, const std::string& path,
                         const nlohmann::json&, const std::string& message) {
  io::reject_at_path(text, file, path, message);
}

}  // namespace

PlanDrawing drawing_of(const scenario::Scenario& s, const planner::PlanResult& result) {
  PlanDrawing d;
  for (const auto& t : result.tasks) {
    PlanDrawing::Task task{result.queried[t.task].name, {}};
    for (const auto& sub : t.subtasks) {
      PlanDrawing::Leg leg{sub.type, s.robots[sub.robot].name, sub.path, std::nullopt};
      if (sub.handoff) leg.handoff_placement = sub.handoff->placement;
      task.legs.push_back(std::move(leg));
    }
    d.tasks.push_back(std::move(task));
  }
  return d;
}

PlanDrawing drawing_from_plan_json(const scenario::Scenario& s, const std::string& text, const std::string& file) {
  const nlohmann::json plan = io::parse_plan_text(text, file);
  const auto number = [&](const nlohmann::json& v, const std::string& path) {
    if (!v.is_number()) reject(text, file, path, v, "expected a number");
    const double value = v.get<double>();
    // The scenario's own limit on coordinates (docs/formats.md section 8).
    if (!std::isfinite(value) || std::abs(value) > 1e6) reject(text, file, path, v, "expected a number within ±10^6");
    return value;
  };
  if (!plan.is_object() || plan.value("format", "") != "itplan-plan")
    reject(text, file, "format", plan.is_object() && plan.contains("format") ? plan["format"] : nlohmann::json(),
           "expected an itplan plan (\"format\": \"itplan-plan\")");
  PlanDrawing d;
  if (!plan.contains("tasks") || !plan["tasks"].is_array())
    reject(text, file, "tasks", "tasks", "expected a list of tasks");
  for (std::size_t i = 0; i < plan["tasks"].size(); ++i) {
    const auto& t = plan["tasks"][i];
    const std::string tp = "tasks[" + std::to_string(i) + "]";
    if (!t.is_object() || !t.contains("task") || !t["task"].is_string() || !t.contains("subtasks") ||
        !t["subtasks"].is_array())
      reject(text, file, tp, t.is_object() && t.contains("task") ? t["task"] : nlohmann::json("task"),
             "expected a task with 'task' and 'subtasks'");
    PlanDrawing::Task task{t["task"].get<std::string>(), {}};
    bool known = false;
    for (const auto& candidate : s.tasks) known = known || candidate.name == task.name;
    if (!known) reject(text, file, tp + ".task", t["task"], "task '" + task.name + "' is not in the scenario");
    for (std::size_t k = 0; k < t["subtasks"].size(); ++k) {
      const auto& sub = t["subtasks"][k];
      const std::string sp = tp + ".subtasks[" + std::to_string(k) + "]";
      if (!sub.is_object() || !sub.contains("agent_type") || !sub["agent_type"].is_string() || !sub.contains("path") ||
          !sub["path"].is_array())
        reject(text, file, sp, "subtasks", "expected a subtask with 'agent_type' and 'path'");
      PlanDrawing::Leg leg;
      const auto* type = s.find_agent_type(sub["agent_type"].get<std::string>());
      if (!type) reject(text, file, sp + ".agent_type", sub["agent_type"], "unknown agent type");
      leg.type = static_cast<int>(type - s.agent_types.data());
      if (sub.contains("robot") && sub["robot"].is_string()) leg.robot = sub["robot"].get<std::string>();
      for (std::size_t p = 0; p < sub["path"].size(); ++p) {
        const auto& pose = sub["path"][p];
        const std::string pp = sp + ".path[" + std::to_string(p) + "]";
        if (!pose.is_array() || pose.size() != 3) reject(text, file, pp, pose, "expected [x, y, theta]");
        leg.path.push_back({number(pose[0], pp), number(pose[1], pp), number(pose[2], pp)});
      }
      if (sub.contains("handoff") && sub["handoff"].is_object() && sub["handoff"].contains("placement")) {
        const auto& placement = sub["handoff"]["placement"];
        if (!placement.is_number_integer() || placement.get<long>() < 0 ||
            placement.get<long>() >= static_cast<long>(s.placements.size()))
          reject(text, file, sp + ".handoff.placement", placement, "no such placement in the scenario");
        leg.handoff_placement = placement.get<int>();
      }
      task.legs.push_back(std::move(leg));
    }
    d.tasks.push_back(std::move(task));
  }
  return d;
}

scenario::Scenario with_plan_placements(const scenario::Scenario& s, const std::string& text, const std::string& file,
                                        std::string& note) {
  note.clear();
  const nlohmann::json plan = io::parse_plan_text(text, file);
  if (!plan.is_object() || !plan.contains("placements")) return s;
  const auto& list = plan["placements"];
  if (!list.is_array()) reject(text, file, "placements", list, "expected a list of placements");
  std::vector<templates::Placement> placements;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& p = list[i];
    const std::string path = "placements[" + std::to_string(i) + "]";
    if (!p.is_object() || !p.contains("template") || !p["template"].is_string() || !p.contains("pose"))
      reject(text, file, path, p, "expected a placement with 'template' and 'pose'");
    const std::string name = p["template"].get<std::string>();
    if (!s.find_template(name))
      reject(text, file, path + ".template", p["template"], "no such template in the scenario");
    const auto& pose = p["pose"];
    if (!pose.is_array() || pose.size() != 3) reject(text, file, path + ".pose", pose, "expected [x, y, theta]");
    double v[3];
    for (std::size_t k = 0; k < 3; ++k) {
      if (!pose[k].is_number() || !std::isfinite(pose[k].get<double>()) || std::abs(pose[k].get<double>()) > 1e6)
        reject(text, file, path + ".pose", pose, "expected [x, y, theta], numbers within ±10^6");
      v[k] = pose[k].get<double>();
    }
    placements.push_back({name, geometry::Pose2{v[0], v[1], v[2]}, std::nullopt});
  }
  bool same = placements.size() == s.placements.size();
  for (std::size_t i = 0; same && i < placements.size(); ++i) {
    const auto& ours = s.placements[i];
    same = ours.pose && ours.template_name == placements[i].template_name &&
           std::abs(ours.pose->x - placements[i].pose->x) < 1e-6 &&
           std::abs(ours.pose->y - placements[i].pose->y) < 1e-6 &&
           std::abs(geometry::angle_difference(ours.pose->theta, placements[i].pose->theta)) < 1e-6;
  }
  if (same) return s;
  const bool automatic = std::any_of(s.placements.begin(), s.placements.end(), [](const auto& p) { return !p.pose; });
  note = "drawn with the plan's " + std::to_string(placements.size()) + " placements (" +
         (automatic ? "the scenario's automatic ones as resolved for the plan" : "they differ from the scenario's") +
         ")";
  scenario::Scenario out = s;
  out.placements = std::move(placements);
  return out;
}

namespace {

// The index in "name[3]..." after `prefix`, if the path starts so.
std::optional<std::size_t> index_after(const std::string& path, const std::string& prefix) {
  if (path.rfind(prefix + "[", 0) != 0) return std::nullopt;
  std::size_t i = prefix.size() + 1, value = 0;
  if (i >= path.size() || !std::isdigit(static_cast<unsigned char>(path[i]))) return std::nullopt;
  for (; i < path.size() && std::isdigit(static_cast<unsigned char>(path[i])) && value < 100000000; ++i)
    value = 10 * value + static_cast<std::size_t>(path[i] - '0');
  return value;
}

std::optional<geometry::Point2> centroid(const geometry::Polygon& polygon) {
  if (polygon.empty()) return std::nullopt;
  geometry::Point2 sum = geometry::Point2::Zero();
  for (const auto& p : polygon) sum += p;
  return geometry::Point2(sum / static_cast<double>(polygon.size()));
}

}  // namespace

std::optional<geometry::Point2> place_of(const scenario::Scenario& s, const std::string& path) {
  if (const auto i = index_after(path, "robots"); i && *i < s.robots.size()) return s.robots[*i].start.position();
  if (const auto i = index_after(path, "tasks"); i && *i < s.tasks.size())
    return path.find(".goal") != std::string::npos ? s.tasks[*i].goal : s.tasks[*i].start;
  if (const auto i = index_after(path, "placements"); i && *i < s.placements.size() && s.placements[*i].pose)
    return s.placements[*i].pose->position();
  if (const auto i = index_after(path, "world.obstacles"); i && *i < s.world.obstacles.size())
    return centroid(s.world.obstacles[*i].polygon);
  if (const auto i = index_after(path, "world.terrain"); i && *i < s.world.terrain.size())
    return centroid(s.world.terrain[*i].polygon);
  if (path.rfind("templates.", 0) == 0) {
    const std::size_t dot = path.find('.', 10);
    const std::string name = path.substr(10, dot == std::string::npos ? std::string::npos : dot - 10);
    const auto* spec = s.find_template(name);
    const auto j = dot == std::string::npos ? std::nullopt : index_after(path.substr(dot + 1), "participants");
    for (const auto& p : s.placements) {
      if (!spec || p.template_name != name || !p.pose) continue;
      if (j && *j < spec->participants.size())
        return geometry::compose(*p.pose, spec->participants[*j].goal).position();
      return p.pose->position();
    }
  }
  return std::nullopt;
}

void add_roadmap(PlanDrawing& d, const graph::Roadmap& roadmap) {
  for (const graph::Edge e : roadmap.edges()) {
    if (!roadmap.usable(e, true)) continue;  // usable motion edges only
    const graph::VertexId a = roadmap.source(e), b = roadmap.target(e);
    if (a > b) continue;  // both directions share one line
    const int layer = roadmap.vertex(a).layer;
    if (layer < 0) continue;
    if (d.roadmap.size() <= static_cast<std::size_t>(layer)) d.roadmap.resize(layer + 1);
    d.roadmap[layer].push_back({roadmap.vertex(a).pose.position(), roadmap.vertex(b).pose.position()});
  }
}

}  // namespace itplan::render
