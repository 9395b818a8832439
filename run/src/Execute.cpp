#include <itplan/run/Execute.hpp>

#include <itplan/Error.hpp>
#include <itplan/io/ExecutionJson.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/run/Simulation.hpp>

#include <algorithm>
#include <limits>

namespace itplan::run {
namespace {

std::vector<schedule::Mover> movers_for(const scenario::Scenario& s) {
  std::vector<int> types;
  for (const auto& r : s.robots) types.push_back(s.agent_type_index(r.type));
  return schedule::movers_of(s.agent_types, types);
}

}  // namespace

execution::ExecutionGraph execution_graph_of(const scenario::Scenario& s, const schedule::Schedule& schedule,
                                             double time_step) {
  return execution::execution_graph(schedule, movers_for(s), time_step);
}

std::string plan_with_execution(const scenario::Scenario& s, const planner::PlanResult& result,
                                const std::string& plan_text) {
  execution::ExecutionGraph graph;
  if (result.stats.schedule_time_step > 0.0)
    graph = execution_graph_of(s, result.schedule, result.stats.schedule_time_step);
  else
    graph.robots.resize(s.robots.size());
  return io::with_execution(plan_text, s, graph);
}

const std::vector<std::string>& execution_policies() {
  static const std::vector<std::string> names{"keep", "reorder", "replan"};
  return names;
}

ExecutedPlan execute_plan(const scenario::Scenario& s, const std::string& plan_text, const io::PlanRecord& record,
                          const ExecuteRequest& request) {
  const auto& policies = execution_policies();
  if (std::find(policies.begin(), policies.end(), request.policy) == policies.end())
    throw UsageError("there is no execution policy '" + request.policy + "' (there are: keep, reorder, replan)");
  // Under replan the session has planned around what it was told; what it
  // was not (stops while driving) is executed as reorder does.
  const auto policy = request.policy == "keep" ? execution::Policy::keep : execution::Policy::reorder;
  const schedule::Schedule schedule = io::scenario_schedule_of(record, s);
  ExecutedPlan out;
  // The grid the plan was scheduled on: its own figure, else the scenario's.
  const double h =
      record.schedule_time_step.value_or(schedule::schedule_time_step(movers_for(s), s.planner.prm.resolution));
  out.graph = execution_graph_of(s, schedule, h);
  // Under replan the session was told of the breakdowns: its history has
  // each robot standing from then on (where the plan had it), and the
  // others planned around it there. Executed again, a robot late by its
  // stops would stand elsewhere, in ways nobody planned round: only what
  // the session was not told (the stops) is executed; the breakdowns are
  // recorded as they were told.
  execution::Faults executed_faults = request.faults;
  if (request.policy == "replan") executed_faults.breakdowns.clear();
  out.run = execution::execute(schedule, out.graph, executed_faults, request.seed, policy, request.stop);
  std::optional<std::pair<double, double>> reaction;
  if (request.policy == "replan") {
    for (const auto& b : request.faults.breakdowns) {
      ++out.run.summary.breakdowns;
      out.run.faults.push_back({b.robot, execution::FaultKind::breakdown, b.time,
                                b.duration ? b.time + *b.duration : std::numeric_limits<double>::infinity(),
                                out.run.executed.robots[b.robot].at(b.time), -1});
    }
    execution::sort_faults(out.run.faults);
    out.run.summary.reassignments = request.reassignments;
    for (const auto& u : request.undelivered_before) {
      out.run.undelivered.push_back(u);
      ++out.run.summary.payloads;
    }
    std::sort(out.run.undelivered.begin(), out.run.undelivered.end(),
              [](const execution::Undelivered& a, const execution::Undelivered& b) { return a.task < b.task; });
    reaction = std::make_pair(quantile(request.reaction_s, 0.5), quantile(request.reaction_s, 0.99));
  }
  if (request.planned_makespan) out.run.summary.planned_makespan = *request.planned_makespan;
  out.plan_json = io::executed_plan_json(plan_text, s, out.graph, out.run);
  out.faults_csv = io::faults_csv(s, out.run);
  out.summary_json = io::execution_summary_json(s, record.tasks, out.run, request.policy, reaction);
  out.summary_text = io::execution_summary_text(out.run, request.policy);
  for (const auto& u : out.run.undelivered)
    out.undelivered.push_back("payload " + record.tasks[u.task] + ": " + io::undelivered_message(s, u));
  return out;
}

}  // namespace itplan::run
