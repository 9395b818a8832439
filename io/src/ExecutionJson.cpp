#include "detail/PlanJsonParts.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/io/CsvField.hpp>
#include <itplan/io/ExecutionJson.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::io {
namespace {

// Not `json`: a unity build puts this beside files that mean nlohmann::json by it.
using Json = detail::json;

Json time_or_null(double t) { return t >= 0.0 && std::isfinite(t) ? Json(t) : Json(nullptr); }

Json execution_json(const scenario::Scenario& s, const execution::ExecutionGraph& graph,
                    const execution::Execution* run) {
  Json robots = Json::array();
  for (std::size_t r = 0; r < graph.robots.size(); ++r) {
    Json steps = Json::array();
    for (std::size_t i = 0; i < graph.robots[r].size(); ++i) {
      const auto& step = graph.robots[r][i];
      Json j = {{"start", step.start}, {"end", step.end}, {"kind", execution::to_string(step.kind)}};
      if (run) {
        j["executed_start"] = time_or_null(run->steps[r][i].start);
        j["executed_end"] = time_or_null(run->steps[r][i].end);
      }
      steps.push_back(j);
    }
    robots.push_back({{"robot", s.robots[r].name}, {"steps", steps}});
  }
  auto dependency_json = [&](const execution::Dependency& d) {
    return Json{{"robot", s.robots[d.step.robot].name},
                {"step", d.step.step},
                {"after", {{"robot", s.robots[d.after.robot].name}, {"step", d.after.step}}},
                {"kind", execution::to_string(d.kind)}};
  };
  Json deps = Json::array();
  for (const auto& d : graph.dependencies) deps.push_back(dependency_json(d));
  Json crossings = Json::array();
  for (std::size_t c = 0; c < graph.crossings.size(); ++c) {
    const auto& x = graph.crossings[c];
    Json j = {{"first", s.robots[x.first].name},
              {"second", s.robots[x.second].name},
              {"keep", x.keep},
              {"turn", dependency_json(x.turn)}};
    if (run) j["turned"] = std::binary_search(run->turned.begin(), run->turned.end(), static_cast<int>(c));
    crossings.push_back(j);
  }
  const auto& st = graph.stats;
  return {{"time_step", graph.time_step},
          {"steps", graph.step_count()},
          {"robots", robots},
          {"dependencies", deps},
          {"crossings", crossings},
          {"stats",
           {{"samples", st.samples},
            {"sample_pairs", st.sample_pairs},
            {"conflicts", st.conflicts},
            {"plan_conflicts", st.plan_conflicts}}}};
}

std::vector<std::string> task_names_of(const Json& plan) {
  std::vector<std::string> names;
  for (const auto& t : plan.at("tasks")) names.push_back(t.at("task").get<std::string>());
  return names;
}

std::string robot_name(const scenario::Scenario& s, int r) { return r >= 0 ? s.robots[r].name : std::string("?"); }

}  // namespace

std::string undelivered_message(const scenario::Scenario& s, const execution::Undelivered& u) {
  if (u.stranded)
    return "stranded on " + robot_name(s, u.robot) + ", down for good since t = " + core::number_text(u.since) + " s";
  std::string m = "not delivered";
  if (u.robot >= 0) m += ": last held by " + robot_name(s, u.robot);
  if (u.waits_on >= 0) m += "; its robots wait on " + robot_name(s, u.waits_on) + ", down for good";
  return m;
}

std::string with_execution(const std::string& plan_text, const scenario::Scenario& s,
                           const execution::ExecutionGraph& graph) {
  Json plan = Json::parse(plan_text);
  plan["execution"] = execution_json(s, graph, nullptr);
  return detail::plan_text(plan);
}

std::string executed_plan_json(const std::string& plan_text, const scenario::Scenario& s,
                               const execution::ExecutionGraph& graph, const execution::Execution& run) {
  Json plan = Json::parse(plan_text);
  const std::vector<std::string> names = task_names_of(plan);
  plan["schedule"] = detail::schedule_json(s, run.executed, names);
  auto& tasks = plan["tasks"];
  for (const auto& e : run.executed.events)
    if (e.kind == schedule::EventKind::dropoff) {
      auto& task = tasks.at(static_cast<std::size_t>(e.task));
      task["delivered"] = e.time;
      task["service_time"] = e.time - task.value("release", 0.0);
    }
  bool stranded = false;
  for (const auto& u : run.undelivered) {
    auto& task = tasks.at(static_cast<std::size_t>(u.task));
    task["status"] = u.stranded ? "stranded" : "unscheduled";
    task.erase("delivered");
    task.erase("service_time");
    task["message"] = undelivered_message(s, u);
    if (u.stranded) task["stranded"] = {{"robot", robot_name(s, u.robot)}, {"since", u.since}};
    stranded = stranded || u.stranded;
  }
  if (!run.undelivered.empty()) plan["status"] = stranded ? "stranded" : "unscheduled";
  if (!run.faults.empty()) plan["faults"] = detail::faults_json(s, run.faults);
  plan["execution"] = execution_json(s, graph, &run);
  return detail::plan_text(plan);
}

std::string faults_csv(const scenario::Scenario& s, const execution::Execution& run) {
  std::string out = "robot,kind,start,end,where\n";
  for (const auto& f : run.faults) {
    const std::string end = std::isfinite(f.end) ? core::exact_text(f.end) : std::string();
    const std::string where = f.kind == execution::FaultKind::closure
                                  ? std::to_string(f.placement)
                                  : core::exact_text(f.where.x) + " " + core::exact_text(f.where.y);
    out += (f.robot >= 0 ? csv_field(s.robots[f.robot].name) : std::string()) + "," + execution::to_string(f.kind) +
           "," + core::exact_text(f.start) + "," + end + "," + where + "\n";
  }
  return out;
}

std::string execution_summary_json(const scenario::Scenario& s, const std::vector<std::string>& task_names,
                                   const execution::Execution& run, const std::string& policy,
                                   std::optional<std::pair<double, double>> reaction_p50_p99) {
  const auto& m = run.summary;
  long stranded = 0;
  for (const auto& u : run.undelivered) stranded += u.stranded;
  Json undelivered = Json::array();
  for (const auto& u : run.undelivered)
    undelivered.push_back({{"task", task_names.at(static_cast<std::size_t>(u.task))},
                           {"status", u.stranded ? "stranded" : "unscheduled"},
                           {"robot", u.robot >= 0 ? Json(s.robots[u.robot].name) : Json(nullptr)},
                           {"message", undelivered_message(s, u)}});
  const double ratio = m.planned_makespan > 0.0 ? m.executed_makespan / m.planned_makespan : 1.0;
  Json out = {{"policy", policy},
              {"planned_makespan", m.planned_makespan},
              {"executed_makespan", m.executed_makespan},
              {"makespan_ratio", ratio},
              {"waiting_s", m.waiting_s},
              {"delays", m.delays},
              {"delayed_s", m.delayed_s},
              {"breakdowns", m.breakdowns},
              {"closures", m.closures},
              {"reorders", m.reorders},
              {"reassignments", m.reassignments},
              {"payloads", m.payloads},
              {"delivered", m.delivered},
              {"stranded", stranded},
              {"deadlocked_robots", m.deadlocked},
              {"reaction_p50_s", reaction_p50_p99 ? Json(reaction_p50_p99->first) : Json(nullptr)},
              {"reaction_p99_s", reaction_p50_p99 ? Json(reaction_p50_p99->second) : Json(nullptr)},
              {"undelivered", undelivered}};
  return out.dump(2) + "\n";
}

std::string execution_summary_text(const execution::Execution& run, const std::string& policy) {
  const auto& m = run.summary;
  const double ratio = m.planned_makespan > 0.0 ? m.executed_makespan / m.planned_makespan : 1.0;
  std::string out = "policy " + policy + ": delivered " + std::to_string(m.delivered) + " of " +
                    std::to_string(m.payloads) + " payloads; makespan " + core::fixed_text(m.executed_makespan, 2) +
                    " s executed, " + core::fixed_text(m.planned_makespan, 2) + " s planned (x" +
                    core::fixed_text(ratio, 3) + ")\n";
  out += "faults: " + std::to_string(m.delays) + " delays (" + core::fixed_text(m.delayed_s, 1) + " s), " +
         std::to_string(m.breakdowns) + " breakdowns, " + std::to_string(m.closures) + " closures; waiting on others " +
         core::fixed_text(m.waiting_s, 1) + " s; deadlocked robots " + std::to_string(m.deadlocked) + "\n";
  return out;
}

}  // namespace itplan::io
