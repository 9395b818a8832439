#include <itplan/run/SimulationUnderFaults.hpp>

#include <itplan/io/PlanRecord.hpp>
#include <itplan/io/PlanWriter.hpp>

#include <nlohmann/json.hpp>

#include <unordered_map>

namespace itplan::run {

SimulationUnderFaults execute_simulation(const scenario::Scenario& s, const Simulation& sim, const std::string& planned,
                                         const ExecuteRequest& request) {
  const io::PlanRecord record = io::read_plan_record(s, planned, "plan.json");
  SimulationUnderFaults out;
  out.executed = execute_plan(s, planned, record, request.policy == "replan" ? with_replanning(request, sim) : request);
  const auto& run = out.executed.run;

  std::unordered_map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < sim.rows.size(); ++i) row_of.emplace(sim.rows[i].task, i);
  out.rows = sim.rows;
  for (auto& row : out.rows) row.pickup = row.delivered = row.service_time = -1.0;
  for (const auto& e : run.executed.events) {
    const auto it = row_of.find(record.tasks.at(static_cast<std::size_t>(e.task)));
    if (it == row_of.end()) continue;
    auto& row = out.rows[it->second];
    if (e.kind == schedule::EventKind::pickup) row.pickup = e.time;
    if (e.kind == schedule::EventKind::dropoff) {
      row.delivered = e.time;
      row.service_time = e.time - row.release;
    }
  }
  for (const auto& u : run.undelivered) {
    const auto it = row_of.find(record.tasks.at(static_cast<std::size_t>(u.task)));
    if (it != row_of.end()) out.rows[it->second].status = u.stranded ? "stranded" : "unscheduled";
  }
  out.summary = summarise(out.rows, sim.offline, sim.summary.replannings);
  out.summary.offline_computed = sim.summary.offline_computed;
  nlohmann::json summary = nlohmann::json::parse(summary_json(out.summary));
  summary["execution"] = nlohmann::json::parse(out.executed.summary_json);
  out.summary_json = summary.dump(2) + "\n";
  return out;
}

ExecuteRequest with_replanning(ExecuteRequest request, const Simulation& sim) {
  request.reassignments = sim.fault_replanning.reassignments;
  request.reaction_s = sim.fault_replanning.reaction_s;
  // What the session could not deliver has no events in its history.
  for (const auto& plan : sim.history.tasks) {
    if (plan.status != planner::Status::stranded && plan.status != planner::Status::unscheduled) continue;
    execution::Undelivered u{plan.task, plan.status == planner::Status::stranded, -1, 0.0, -1};
    if (plan.stranded) u.robot = plan.stranded->robot, u.since = plan.stranded->since;
    request.undelivered_before.push_back(u);
  }
  return request;
}

ExecutedPlan execute_replanning(planner::Planner& planner, const io::PlanRecord& record, std::uint64_t seed,
                                const ExecuteRequest& request) {
  std::vector<scenario::Task> tasks;
  for (const auto& name : record.tasks)
    for (const auto& t : planner.scenario().tasks)
      if (t.name == name) tasks.push_back(t);
  // The plan's tasks are known at once, as to Planner::plan, which improves them.
  const Simulation sim = simulate(planner, tasks,
                                  {.window = std::nullopt,
                                   .stop = request.stop,
                                   .told = &request.faults,
                                   .offline = false,
                                   .improvement_iterations = planner.scenario().planner.improvement_iterations,
                                   .known_at_start = true});
  scenario::Scenario s = planner.scenario();
  s.tasks = sim.tasks;
  const std::string plan_text = io::plan_json(s, sim.history, seed);
  const io::PlanRecord replanned = io::read_plan_record(s, plan_text, "plan.json");
  ExecuteRequest told = with_replanning(request, sim);
  told.planned_makespan = io::scenario_schedule_of(record, planner.scenario()).makespan;
  return execute_plan(s, plan_text, replanned, told);
}

}  // namespace itplan::run
