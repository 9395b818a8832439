#include "support/PlanChecker.hpp"
#include "support/CheckerSteps.hpp"

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/Motion.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace itplan::test {

bool same_pose(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 1e-6 && std::abs(geometry::angle_difference(a.theta, b.theta)) < 1e-6;
}

std::string car_step_problem(const geometry::AgentType& type, const geometry::Pose2& q, const geometry::Pose2& p) {
  if (type.holonomic()) return {};
  const double chord = std::hypot(p.x - q.x, p.y - q.y);
  const double turn = geometry::angle_difference(q.theta, p.theta);
  if (chord < 1e-9) return std::abs(turn) < 1e-9 ? std::string() : "turns on the spot";
  const double mean = q.theta + 0.5 * turn;
  const double along = ((p.x - q.x) * std::cos(mean) + (p.y - q.y) * std::sin(mean)) / chord;
  if (along < 1.0 - 1e-6 && !(type.reversible() && along < -1.0 + 1e-6)) return "does not move along its heading";
  if (chord < 2.0 * type.kinematics.turning_radius * std::abs(std::sin(0.5 * turn)) * (1.0 - 1e-6))
    return "turns tighter than its radius";
  return {};
}

double step_duration(const geometry::AgentType& type, const geometry::Pose2& q, const geometry::Pose2& p) {
  if (type.holonomic()) return geometry::motion_duration(type, q, p);
  const double chord = std::hypot(p.x - q.x, p.y - q.y);
  const double turn = std::abs(geometry::angle_difference(q.theta, p.theta));
  if (turn < 1e-12) return chord / type.speed;
  const double arc = chord * (0.5 * turn) / std::sin(0.5 * turn);
  return std::max(arc / type.speed, turn / type.angular_speed);
}

namespace {

// Each type's free space for paths read as outside tools read them: poses
// joined by straight motions (for a type with a turning radius, the
// planner's own motion is a curve; its written steps are straight).
std::vector<geometry::FreeSpace> straight_join_spaces(const scenario::Scenario& s,
                                                      const std::vector<geometry::FreeSpace>& spaces) {
  std::vector<geometry::FreeSpace> out;
  for (std::size_t t = 0; t < spaces.size(); ++t) {
    if (s.agent_types[t].holonomic()) {
      out.push_back(spaces[t]);
      continue;
    }
    geometry::AgentType straight = s.agent_types[t];
    straight.kinematics = {};
    out.emplace_back(s.world, straight);
  }
  return out;
}

}  // namespace

CheckReport check_plan(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& spaces,
                       const nlohmann::json& plan) {
  CheckReport report;
  auto fail = [&](const std::string& what) { report.problems.push_back(what); };
  constexpr double eps = 1e-6;
  auto type_index = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < s.agent_types.size(); ++i)
      if (s.agent_types[i].name == name) return static_cast<int>(i);
    return -1;
  };
  auto robot_type = [&](const std::string& name) -> std::string {
    for (const auto& r : s.robots)
      if (r.name == name) return r.type;
    return "";
  };
  auto pose_of = [](const nlohmann::json& j) { return geometry::Pose2{j.at(0), j.at(1), j.at(2)}; };

  for (const char* key : {"format", "version", "scenario", "seed", "status", "tasks", "stats"})
    if (!plan.contains(key)) fail(std::string("missing key ") + key);
  if (!report.ok()) return report;
  if (plan["format"] != "itplan-plan" || plan["version"] != 1) fail("wrong format or version");
  for (const char* key : {"preprocessing_s", "planning_s", "motion_queries", "roadmap_vertices", "roadmap_edges"})
    if (!plan["stats"].contains(key)) fail(std::string("missing stats.") + key);
  const auto& placements = s.placements;
  const double resolution = s.planner.prm.resolution / 4;
  const std::vector<geometry::FreeSpace> joins = straight_join_spaces(s, spaces);

  for (const auto& t : plan["tasks"]) {
    const std::string name = t.at("task");
    const scenario::Task* task = nullptr;
    for (const auto& candidate : s.tasks)
      if (candidate.name == name) task = &candidate;
    if (!task) {
      fail("unknown task " + name);
      continue;
    }
    const auto& subtasks = t.at("subtasks");
    if (plan["status"] == "solved" && subtasks.empty()) fail(name + ": solved without subtasks");
    if (subtasks.empty()) continue;
    double cost = 0.0;
    for (std::size_t i = 0; i < subtasks.size(); ++i) {
      const auto& sub = subtasks[i];
      const std::string where = name + " subtask " + std::to_string(i);
      const int type = type_index(sub.at("agent_type"));
      if (type < 0) {
        fail(where + ": unknown agent type");
        continue;
      }
      if (robot_type(sub.at("robot")) != sub.at("agent_type")) fail(where + ": robot of the wrong type");
      const auto& path = sub.at("path");
      if (path.empty()) {
        fail(where + ": empty path");
        continue;
      }
      double duration = 0.0;
      for (std::size_t k = 0; k < path.size(); ++k) {
        const geometry::Pose2 p = pose_of(path[k]);
        if (!spaces[type].is_valid(p)) fail(where + ": invalid pose " + std::to_string(k));
        if (k == 0) continue;
        const geometry::Pose2 q = pose_of(path[k - 1]);
        const std::string step = std::to_string(k - 1) + "-" + std::to_string(k);
        if (!joins[type].is_motion_valid(q, p, resolution)) fail(where + ": invalid motion " + step);
        const auto& at = s.agent_types[type];
        if (const std::string why = car_step_problem(at, q, p); !why.empty())
          fail(where + ": step " + step + " " + why);
        if (!at.holonomic() && std::hypot(p.x - q.x, p.y - q.y) > s.planner.prm.resolution + 1e-9)
          fail(where + ": step " + step + " is longer than the resolution");
        duration += step_duration(at, q, p);
      }
      if (std::abs(duration - sub.at("duration").get<double>()) > eps) fail(where + ": duration does not add up");
      cost += sub.at("duration").get<double>();
      const geometry::Pose2 first = pose_of(path.front()), last = pose_of(path.back());
      if (i == 0 && std::hypot(first.x - task->start.x(), first.y - task->start.y()) > task->radius + eps)
        fail(where + ": picks up too far from the task start");
      if (i + 1 == subtasks.size()) {
        if (!sub.at("handoff").is_null()) fail(where + ": the last subtask hands over");
        if (std::hypot(last.x - task->goal.x(), last.y - task->goal.y()) > task->radius + eps)
          fail(where + ": drops off too far from the task goal");
        continue;
      }
      const auto& h = sub.at("handoff");
      if (h.is_null()) {
        fail(where + ": no hand-off before the next subtask");
        continue;
      }
      const int p = h.at("placement");
      if (p < 0 || p >= static_cast<int>(placements.size())) {
        fail(where + ": hand-off at an unknown placement");
        continue;
      }
      const auto* spec = s.find_template(placements[p].template_name);
      if (h.at("template") != spec->name) fail(where + ": hand-off template is not the placement's");
      if (std::abs(h.at("cost").get<double>() - spec->handoff_cost) > eps) fail(where + ": hand-off cost is wrong");
      cost += h.at("cost").get<double>();
      // The subtask ends at one participant's interaction pose, the next starts at another's.
      const auto& next = subtasks[i + 1];
      const geometry::Pose2 next_first = pose_of(next.at("path").front());
      bool matched = false;
      for (std::size_t a = 0; a < spec->participants.size() && !matched; ++a) {
        for (std::size_t b = 0; b < spec->participants.size() && !matched; ++b) {
          if (a == b) continue;
          const auto& pa = spec->participants[a];
          const auto& pb = spec->participants[b];
          // A part lists one type, or several that may take it (type: [truck, lorry]).
          const auto takes = [](const templates::Participant& part, const std::string& wanted) {
            return part.type == wanted ||
                   std::find(part.alternatives.begin(), part.alternatives.end(), wanted) != part.alternatives.end();
          };
          matched = takes(pa, sub.at("agent_type")) && takes(pb, next.at("agent_type")) &&
                    same_pose(last, geometry::compose(*placements[p].pose, pa.goal)) &&
                    same_pose(next_first, geometry::compose(*placements[p].pose, pb.goal));
        }
      }
      if (!matched) fail(where + ": the hand-off is not at the interaction poses of placement " + std::to_string(p));
      if (next.at("robot") == sub.at("robot")) fail(where + ": a robot hands over to itself");
    }
    if (std::abs(cost - t.at("cost").get<double>()) > 1e-6) fail(name + ": cost does not add up");
  }
  check_schedule(s, joins, plan, report);
  return report;
}

}  // namespace itplan::test
