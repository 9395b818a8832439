// The files of execution (docs/formats.md section 11): plan.json's
// "execution", the executed history, faults.csv and summary.json.
#pragma once

#include <itplan/execution/Executor.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <optional>
#include <string>
#include <utility>

namespace itplan::io {

// `plan_text` (plan.json of the scenario, as written or checked by
// read_plan_record) with `execution`: the graph of its schedule.
std::string with_execution(const std::string& plan_text, const scenario::Scenario& s,
                           const execution::ExecutionGraph& graph);

// The executed history: `plan_text`'s plan with the actual trajectories and
// event times, each step's actual times beside its planned ones, and the
// payloads not delivered marked (`stranded` on a robot down for good, else
// `unscheduled`), each with a message naming the robot.
std::string executed_plan_json(const std::string& plan_text, const scenario::Scenario& s,
                               const execution::ExecutionGraph& graph, const execution::Execution& run);

// Why a payload was not delivered, naming the robot: "stranded on boat1,
// down for good since t = 40 s".
std::string undelivered_message(const scenario::Scenario& s, const execution::Undelivered& u);

// faults.csv: robot,kind,start,end,where (an open end is empty; where: "x y"
// of the robot, or the placement's index for a closure).
std::string faults_csv(const scenario::Scenario& s, const execution::Execution& run);

// summary.json, with the policy's name.
std::string execution_summary_json(const scenario::Scenario& s, const std::vector<std::string>& task_names,
                                   const execution::Execution& run, const std::string& policy,
                                   std::optional<std::pair<double, double>> reaction_p50_p99 = std::nullopt);

// The summary's lines for standard output.
std::string execution_summary_text(const execution::Execution& run, const std::string& policy);

}  // namespace itplan::io
