#include "detail/PlanJsonParts.hpp"

#include <itplan/Error.hpp>
#include <itplan/io/OutputFile.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace itplan::io {
namespace {

using detail::json;

json pose(const geometry::Pose2& p) { return json::array({p.x, p.y, p.theta}); }

json subtask_json(const scenario::Scenario& s, const search::Subtask& sub) {
  json path = json::array();
  for (const auto& p : sub.path) path.push_back(pose(p));
  json handoff = nullptr;
  if (sub.handoff) {
    handoff = {{"template", s.templates[sub.handoff->template_index].name},
               {"placement", sub.handoff->placement},
               {"cost", sub.handoff->cost}};
  }
  json out = {{"agent_type", s.agent_types[sub.type].name},
              {"robot", s.robots[sub.robot].name},
              {"path", path},
              {"duration", sub.duration},
              {"handoff", handoff}};
  if (sub.planned_duration) out["planned_duration"] = *sub.planned_duration;
  return out;
}

// Puts each list of numbers (a pose, a point) on one line: "[5.0, 30.0, 0.0]".
std::string collapse_number_lists(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '[') {
      const std::size_t close = text.find_first_of("[]{}\"", i + 1);
      if (close != std::string::npos && text[close] == ']') {
        std::string inner;
        bool numbers = true;
        for (std::size_t k = i + 1; k < close && numbers; ++k) {
          const char c = text[k];
          if (c == ' ' || c == '\n') continue;
          numbers = std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' || c == 'e' ||
                    c == 'E' || c == ',';
          inner += c == ',' ? std::string(", ") : std::string(1, c);
        }
        if (numbers) {
          out += "[" + inner + "]";
          i = close;
          continue;
        }
      }
    }
    out += text[i];
  }
  return out;
}

}  // namespace

namespace detail {

std::string plan_text(const json& plan) { return collapse_number_lists(plan.dump(2)) + "\n"; }

json faults_json(const scenario::Scenario& s, const std::vector<execution::FaultRecord>& faults) {
  json out = json::array();
  for (const auto& f : faults) {
    json entry = {{"kind", execution::to_string(f.kind)}};
    if (f.kind == execution::FaultKind::closure)
      entry["placement"] = f.placement;
    else
      entry["robot"] = s.robots.at(static_cast<std::size_t>(f.robot)).name;
    entry["start"] = f.start;
    entry["end"] = std::isfinite(f.end) ? json(f.end) : json(nullptr);
    if (f.kind != execution::FaultKind::closure) entry["at"] = {f.where.x, f.where.y, f.where.theta};
    out.push_back(std::move(entry));
  }
  return out;
}

json schedule_json(const scenario::Scenario& s, const schedule::Schedule& schedule,
                   const std::vector<std::string>& task_names) {
  json robots = json::array();
  for (std::size_t r = 0; r < schedule.robots.size(); ++r) {
    json trajectory = json::array();
    for (const auto& p : schedule.robots[r].points())
      trajectory.push_back(json::array({p.t, p.pose.x, p.pose.y, p.pose.theta}));
    const schedule::RobotUse use = schedule::robot_use(schedule, static_cast<int>(r));
    robots.push_back({{"robot", s.robots[r].name},
                      {"busy_s", use.busy()},
                      {"finished_s", use.finished},
                      {"trajectory", trajectory}});
  }
  json events = json::array();
  for (const auto& e : schedule.events) {
    json event = {{"time", e.time},
                  {"task", task_names[e.task]},
                  {"event", schedule::to_string(e.kind)},
                  {"robot", s.robots[e.robot].name}};
    if (e.kind == schedule::EventKind::handoff) {
      event["to"] = s.robots[e.to].name;
      event["placement"] = e.placement;
      event["duration"] = e.duration;
    }
    events.push_back(event);
  }
  return {{"makespan", schedule.makespan}, {"robots", robots}, {"events", events}};
}

}  // namespace detail

std::string plan_json(const scenario::Scenario& s, const planner::PlanResult& result, std::uint64_t seed) {
  json tasks = json::array();
  for (const auto& t : result.tasks) {
    json subtasks = json::array();
    for (const auto& sub : t.subtasks) subtasks.push_back(subtask_json(s, sub));
    json task = {{"task", result.queried[t.task].name},
                 {"status", planner::to_string(t.status)},
                 {"release", result.queried[t.task].release},
                 {"cost", t.status == planner::Status::solved || t.status == planner::Status::stranded ? json(t.cost)
                                                                                                       : json(nullptr)},
                 {"subtasks", subtasks}};
    if (t.status == planner::Status::solved) task["roadmap_cost"] = t.roadmap_cost;
    if (t.planned_cost) task["planned_cost"] = *t.planned_cost;
    if (t.status == planner::Status::solved) task["estimated_finish"] = t.estimated_finish;
    // When the payload arrived, and how long it waited and travelled from its release.
    if (const double d = schedule::event_time(result.schedule, t.task, schedule::EventKind::dropoff); d >= 0) {
      task["delivered"] = d;
      task["service_time"] = d - result.queried[t.task].release;
    }
    if (!t.message.empty()) task["message"] = t.message;
    if (t.stranded)
      task["stranded"] = {{"robot", s.robots.at(static_cast<std::size_t>(t.stranded->robot)).name},
                          {"since", t.stranded->since}};
    tasks.push_back(task);
  }
  json placements = json::array();
  for (const auto& p : s.placements) placements.push_back({{"template", p.template_name}, {"pose", pose(*p.pose)}});
  const auto& st = result.stats;
  json stats = {
      {"preprocessing_s", st.preprocessing_s()},
      {"planning_s", st.planning_s()},
      {"templates_s", st.templates_s},
      {"roadmaps_s", st.roadmaps_s},
      {"search_s", st.search_s},
      {"auction_s", st.auction_s},
      {"smoothing_s", st.smoothing_s},
      {"schedule_s", st.schedule_s},
      {"smoothing_checks", st.smoothing.checks},
      {"motion_queries", st.motion_queries},
      {"lazy_searches", st.graph_searches},
      {"edge_checks", st.edge_checks},
      {"lattice_states", st.lattice_states},
      {"lattice_s", st.lattice_s},
      {"roadmap_vertices", st.roadmap_vertices},
      {"roadmap_edges", st.roadmap_edges},
      {"schedule_legs", st.schedule.legs},
      {"schedule_expansions", st.schedule.expansions},
      {"give_ways", st.schedule.give_ways},
      {"reorders", st.schedule.reorders},
      {"schedule_time_step", st.schedule_time_step},
      {"makespan_lower_bound", st.makespan_bound.value},
      {"makespan_bound", {{"delivery", st.makespan_bound.delivery}, {"workload", st.makespan_bound.workload}}},
      {"improvement",
       {{"iterations", st.improvement.iterations},
        {"accepted", st.improvement.accepted},
        {"makespan_before", st.improvement.makespan_before}}}};
  if (result.method == planner::Method::ffrob)
    stats["tmp"] = {{"states_expanded", st.ffrob.expanded},
                    {"states_evaluated", st.ffrob.evaluated},
                    {"hill_climbing_failures", st.ffrob.hill_climbing_failures}};
  json warnings = json::array();
  for (const auto& w : result.warnings) warnings.push_back(w);
  std::vector<std::string> names;
  for (const auto& t : result.queried) names.push_back(t.name);
  json plan = {{"format", "itplan-plan"},
               {"version", 1},
               {"scenario", s.name},
               {"seed", seed},
               {"method", planner::to_string(result.method)},
               {"status", planner::to_string(result.status)},
               {"placements", placements},
               {"tasks", tasks},
               {"schedule", detail::schedule_json(s, result.schedule, names)},
               {"warnings", warnings},
               {"stats", stats}};
  if (!result.faults.empty()) plan["faults"] = detail::faults_json(s, result.faults);
  return detail::plan_text(plan);
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  write_output(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

}  // namespace itplan::io
