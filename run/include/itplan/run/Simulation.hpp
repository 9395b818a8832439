// The online simulation behind `itplan simulate` (docs/formats.md section
// 9): a stream of payloads revealed at their release times to a session
// (planner/Session.hpp), replanned at each arrival or once a window, then
// the same tasks planned offline, all known at t = 0 with their releases
// kept, as the clairvoyant reference.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/execution/Faults.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/Session.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::run {

// A Poisson stream of `count` payloads at `per_minute` on average, each
// between two random points where some agent type with a robot can stand
// (at one of eight headings), at least twice the task radius apart. The
// same seed gives the same stream.
std::vector<scenario::Task> poisson_stream(const planner::Planner& planner, double per_minute, int count,
                                           std::uint64_t seed);

// The shortest window: one replanning a millisecond is already more than
// any stream needs.
inline constexpr double kMinWindow = 1e-3;

struct SimulationOptions {
  std::optional<double> window;  // seconds, kMinWindow to max_time (UsageError else); none: replan at each release
  // The whole run: tasks not yet revealed when it stops are `timeout`, and
  // the offline reference is then not computed.
  core::StopCondition stop{};
  // Policy replan (docs/formats.md section 11): breakdowns and closures the
  // session is told of as they happen (a breakdown at its time, a closure
  // at its start), each answered by replanning what has not begun. Null:
  // the session knows nothing of the faults.
  const execution::Faults* told = nullptr;
  bool offline = true;              // false: no offline reference (its figures are then 0)
  long improvement_iterations = 0;  // the session's (Session::set_improvement_iterations)
  bool known_at_start = false;      // every task added at 0 (releases kept), as a plan knows them
};

// What telling the session of the faults did (SimulationOptions::told).
struct FaultReplanning {
  std::vector<double> reaction_s;  // wall time of each fault's replanning, in order
  long reassignments = 0;          // tasks whose robots a fault's replanning changed
};

// One task of the run, as arrivals.csv has it.
struct ArrivalRow {
  std::string task;
  double release = 0.0;
  double pickup = -1.0;     // -1: never
  double delivered = -1.0;  // -1: never
  double service_time = -1.0;
  double replan_s = 0.0;  // the replanning its arrival caused (shared within a window)
  std::string status;     // planner::to_string of the task's outcome
};

struct SimulationSummary {
  int payloads = 0;
  int delivered = 0;
  double span_s = 0.0;               // from 0 to the last dropoff
  double throughput_per_hour = 0.0;  // delivered / span
  double mean_service_s = 0.0;       // over delivered payloads
  double p95_service_s = 0.0;
  double p50_replan_s = 0.0;
  double p99_replan_s = 0.0;
  int replannings = 0;
  int offline_delivered = 0;
  double offline_mean_service_s = 0.0;
  double service_ratio = 0.0;    // online mean / offline mean (0 when the offline mean is 0)
  bool offline_computed = true;  // false: the time limit ran out first (its figures are then 0)
};

struct Simulation {
  std::vector<scenario::Task> tasks;  // in release order
  planner::PlanResult history;        // the executed plan
  planner::PlanResult offline;        // the clairvoyant reference (when offline_computed)
  bool offline_computed = false;
  std::vector<planner::Replanning> replannings;  // the faults' too, with their cause
  FaultReplanning fault_replanning;
  std::vector<ArrivalRow> rows;  // one a task, in release order
  SimulationSummary summary;
};

// Runs the stream (tasks sorted by release, stably) through a session over
// the built planner, then the offline reference. The planner is used by one
// then the other; it is as built afterwards.
Simulation simulate(planner::Planner& planner, std::vector<scenario::Task> tasks, const SimulationOptions& options);

// The summary of rows (and the offline plan): what summary.json holds.
SimulationSummary summarise(const std::vector<ArrivalRow>& rows, const planner::PlanResult& offline, int replannings);

// The q-quantile (0..1) of values by linear interpolation between order
// statistics (numpy's default); 0 for none.
double quantile(std::vector<double> values, double q);

// arrivals.csv and summary.json as text.
std::string arrivals_csv(const std::vector<ArrivalRow>& rows);
std::string summary_json(const SimulationSummary& summary);

}  // namespace itplan::run
