#include <itplan/run/SimulationUnderFaults.hpp>

#include <itplan/io/PlanRecord.hpp>

#include <nlohmann/json.hpp>

#include <unordered_map>

namespace itplan::run {

SimulationUnderFaults execute_simulation(const scenario::Scenario& s, const Simulation& sim, const std::string& planned,
                                         const ExecuteRequest& request) {
  const io::PlanRecord record = io::read_plan_record(s, planned, "plan.json");
  SimulationUnderFaults out;
  out.executed = execute_plan(s, planned, record, request);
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

}  // namespace itplan::run
