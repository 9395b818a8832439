// `itplan simulate` with fault options (docs/formats.md section 11): the
// session plans the stream as it comes, knowing nothing of the faults; its
// history is then executed by its execution graph under them, and the
// stream's figures are those of what happened.
#pragma once

#include <itplan/run/Execute.hpp>
#include <itplan/run/Simulation.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace itplan::run {

struct SimulationUnderFaults {
  ExecutedPlan executed;         // plan.json (the executed history), faults.csv
  std::vector<ArrivalRow> rows;  // arrivals.csv: pickups, deliveries and service times as they happened
  SimulationSummary summary;     // of those rows
  std::string summary_json;      // summary.json: the stream's figures, with the execution's under "execution"
};

// `s` is the scenario with the stream's tasks (what plan.json names);
// `planned` is plan.json of the session's history (io::plan_json of sim.history).
SimulationUnderFaults execute_simulation(const scenario::Scenario& s, const Simulation& sim, const std::string& planned,
                                         const ExecuteRequest& request);

// `request` with what the session's replanning did in `sim` (policy replan).
ExecuteRequest with_replanning(ExecuteRequest request, const Simulation& sim);

// `itplan execute --policy replan`: the plan's tasks planned again by an
// online session over the built planner, at their releases, told of each
// breakdown and closure as it happens; its history then executed under
// every fault as reorder does. The summary's planned makespan is the
// plan's own (`record`'s), which the session's may differ from.
ExecutedPlan execute_replanning(planner::Planner& planner, const io::PlanRecord& record, std::uint64_t seed,
                                const ExecuteRequest& request);

}  // namespace itplan::run
