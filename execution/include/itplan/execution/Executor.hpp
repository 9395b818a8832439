// Executing a schedule by its execution graph under faults: a
// discrete-event simulation of the fleet (docs/formats.md section 11).
// Every step begins once all it depends on (in force) have finished, and
// never before its planned start. A robot stopped by a delay or a
// breakdown holds back only the steps that depend on it.
// Not in the paper: executing its schedules when robots do not keep time.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/execution/ExecutionGraph.hpp>
#include <itplan/execution/Faults.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace itplan::execution {

// keep: the order at every crossing and hand-off is the schedule's (the
// reference). reorder: a robot that waits at a crossing for one that has
// not reached it yet goes first (ExecutionGraph's Crossing turned round)
// when the late one is expected to get there only after it has left, and
// the graph of what is still to do stays acyclic; the estimate knows where
// each robot is, whether it is stopped, a stop's average length and when a
// breakdown is over, not the future. Both are collision-free and
// deadlock-free under any delays: every order kept or turned keeps each
// conflict of the crossing apart, and an acyclic graph always has a step
// that can go.
enum class Policy { keep, reorder };
const char* to_string(Policy policy);

struct StepTimes {
  double start = -1.0, end = -1.0;  // actual; -1 when it never began (or never ended)
};

// A payload that was not delivered, and why.
struct Undelivered {
  int task = -1;
  bool stranded = false;  // on a robot down for good
  int robot = -1;         // who holds it (or last held it); -1 before its pickup
  double since = 0.0;     // stranded: when that robot broke down
  int waits_on = -1;      // not stranded: the robot down for good that its robots wait on, if any
};

struct ExecutionSummary {
  double planned_makespan = 0.0;
  double executed_makespan = 0.0;  // the last dropoff that happened
  double waiting_s = 0.0;          // robots standing beyond their planned times for others' steps
  long delays = 0;
  double delayed_s = 0.0;  // stopped by delays
  long breakdowns = 0;
  long closures = 0;
  long reorders = 0;
  long reassignments = 0;
  long delivered = 0, payloads = 0;
  long deadlocked = 0;     // robots stuck with no one down for good to wait on (0: the graph's guarantee)
  bool cut_short = false;  // the stop condition ended the simulation first
};

struct Execution {
  schedule::Schedule executed;                // actual trajectories; events of delivered payloads only
  std::vector<std::vector<StepTimes>> steps;  // per robot and step of the graph
  std::vector<FaultRecord> faults;            // in time order
  std::vector<Undelivered> undelivered;       // by task
  std::vector<int> turned;                    // the crossings turned round (reorder), in index order
  // Per event of the schedule executed, in its order: when it happened; -1
  // when it never did (a payload not delivered keeps the events it had).
  std::vector<double> event_times;
  ExecutionSummary summary;
};

// Executes `schedule` by `graph` (built from it) under `faults`; the same
// seed gives the same execution. With no faults the executed schedule is
// the planned one.
// `stop` ends it early (ExecutionSummary::cut_short): what had not happened by then is not done.
Execution execute(const schedule::Schedule& schedule, const ExecutionGraph& graph, const Faults& faults,
                  std::uint64_t seed, Policy policy = Policy::reorder, const core::StopCondition& stop = {});

}  // namespace itplan::execution
