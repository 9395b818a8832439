// A plan executed under faults, from plan.json to the files `itplan
// execute` writes (docs/formats.md section 11), and a plan's execution
// graph, for `itplan plan --execution`, the service and Python alike.
#pragma once

#include <itplan/execution/Executor.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/scenario/Scenario.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::run {

// The execution graph of a schedule of the scenario's robots, on the grid
// of `time_step` (the schedule's: PlanStats::schedule_time_step).
execution::ExecutionGraph execution_graph_of(const scenario::Scenario& s, const schedule::Schedule& schedule,
                                             double time_step);

// `plan_text` (plan_json of `result`) with the execution graph of its
// schedule; an empty graph when nothing was scheduled.
std::string plan_with_execution(const scenario::Scenario& s, const planner::PlanResult& result,
                                const std::string& plan_text);

// The policies, by name: "keep", "reorder", "replan" (a session's: simulate,
// and execute through one, run/ExecuteReplanning.hpp).
const std::vector<std::string>& execution_policies();
// "reorder": never behind keep on the mean makespan in docs/performance.md's runs.
inline constexpr const char* kDefaultExecutionPolicy = "reorder";

struct ExecuteRequest {
  execution::Faults faults;
  std::string policy = kDefaultExecutionPolicy;
  std::uint64_t seed = 1;
  core::StopCondition stop;  // the executed history ends where it ran out (ExecutionSummary::cut_short)
  // Policy replan: what the session's replanning did (summary.json's
  // reassignments and reaction times), and the payloads it left
  // undelivered, with no events in the plan (Undelivered::task indexes the
  // plan's tasks).
  long reassignments = 0;
  std::vector<double> reaction_s;
  std::vector<execution::Undelivered> undelivered_before;
  std::optional<double> planned_makespan;  // the summary's, when not the executed plan's own
};

struct ExecutedPlan {
  execution::ExecutionGraph graph;
  execution::Execution run;
  std::string plan_json;  // the executed history
  std::string faults_csv;
  std::string summary_json;
  std::string summary_text;              // for standard output
  std::vector<std::string> undelivered;  // one sentence a payload not delivered, naming it and the robot
};

// Executes plan.json's `plan_text`, read as `record` (io::read_plan_record)
// for the scenario. Throws itplan::UsageError for a policy there is not.
ExecutedPlan execute_plan(const scenario::Scenario& s, const std::string& plan_text, const io::PlanRecord& record,
                          const ExecuteRequest& request);

}  // namespace itplan::run
