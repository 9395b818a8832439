// What a map draws of a plan: from the planner's result, or read from plan.json.
#include <itplan/io/JsonReader.hpp>
#include <itplan/io/PlanText.hpp>

#include <itplan/io/Diagnostic.hpp>
#include <itplan/render/Picture.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace itplan::render {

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
  using nlohmann::json;
  const json plan = io::parse_plan_text(text, file);
  const io::JsonReader read(text, file);
  if (!plan.is_object() || plan.value("format", "") != "itplan-plan")
    read.reject("format", "expected an itplan plan (\"format\": \"itplan-plan\")");
  PlanDrawing d;
  const json& tasks = read.list(read.member(plan, "tasks", "tasks"), "tasks", "tasks");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string tp = "tasks[" + std::to_string(i) + "]";
    PlanDrawing::Task task{read.text(read.member(tasks[i], "task", tp), tp + ".task"), {}};
    bool known = false;
    for (const auto& candidate : s.tasks) known = known || candidate.name == task.name;
    if (!known) read.reject(tp + ".task", "task '" + task.name + "' is not in the scenario");
    const json& subtasks = read.list(read.member(tasks[i], "subtasks", tp), tp + ".subtasks", "subtasks");
    for (std::size_t k = 0; k < subtasks.size(); ++k) {
      const json& sub = subtasks[k];
      const std::string sp = tp + ".subtasks[" + std::to_string(k) + "]";
      PlanDrawing::Leg leg;
      const std::string type_name = read.text(read.member(sub, "agent_type", sp), sp + ".agent_type");
      const auto* type = s.find_agent_type(type_name);
      if (!type) read.reject(sp + ".agent_type", "agent type '" + type_name + "' is not in the scenario");
      leg.type = static_cast<int>(type - s.agent_types.data());
      if (sub.contains("robot") && sub["robot"].is_string()) leg.robot = sub["robot"].get<std::string>();
      const json& path = read.list(read.member(sub, "path", sp), sp + ".path", "poses");
      for (std::size_t p = 0; p < path.size(); ++p)
        leg.path.push_back(read.pose(path[p], sp + ".path[" + std::to_string(p) + "]"));
      if (sub.contains("handoff") && sub["handoff"].is_object() && sub["handoff"].contains("placement"))
        leg.handoff_placement = read.index(sub["handoff"]["placement"], sp + ".handoff.placement", s.placements.size(),
                                           "one of the scenario's placements");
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
  const io::JsonReader read(text, file);
  const auto& list = read.list(plan["placements"], "placements", "placements");
  std::vector<templates::Placement> placements;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "placements[" + std::to_string(i) + "]";
    const std::string name = read.text(read.member(list[i], "template", path), path + ".template");
    if (!s.find_template(name)) read.reject(path + ".template", "template '" + name + "' is not in the scenario");
    placements.push_back({name, read.pose(read.member(list[i], "pose", path), path + ".pose"), std::nullopt});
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
