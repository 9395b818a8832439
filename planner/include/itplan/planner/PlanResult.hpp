// What one query returns: each task's flow with its robots (or why not), the
// schedule of every robot, and the figures of each stage.
#pragma once

#include <itplan/baseline/FfrobPlanner.hpp>
#include <itplan/execution/Faults.hpp>
#include <itplan/planner/Status.hpp>
#include <itplan/scenario/Task.hpp>
#include <itplan/schedule/MakespanBound.hpp>
#include <itplan/schedule/Schedule.hpp>
#include <itplan/search/PathSmoothing.hpp>
#include <itplan/search/Subtask.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace itplan::planner {

struct TaskPlan {
  int task = -1;  // index into PlanResult::queried
  Status status = Status::infeasible;
  double cost = 0.0;          // sum of the subtasks' durations and hand-off costs
  double roadmap_cost = 0.0;  // the same for the paths as the search found them, before smoothing
  // The same for the paths planned (smoothed): `cost` unless a carrier detoured
  // round someone in the schedule, when `cost` is what was driven. Never above roadmap_cost.
  std::optional<double> planned_cost;
  double estimated_finish = 0.0;  // the auction's dropoff time, as if no robot were in another's way
  std::vector<search::Subtask> subtasks;
  std::string message;  // why it is infeasible, or that time ran out
  // Status::stranded: the robot down for good that holds the payload, and since when.
  struct Stranded {
    int robot = -1;
    double since = 0.0;
  };
  std::optional<Stranded> stranded;
};

// What the improvement loop did.
struct ImprovementStats {
  long iterations = 0;         // candidate schedules made
  long accepted = 0;           // of them kept
  double makespan_before = 0;  // the makespan before the loop
};

struct PlanStats {
  double templates_s = 0;  // Alg. 1
  double roadmaps_s = 0;   // tiling, layers (Alg. 2)
  double search_s = 0;     // task nodes and the combined-roadmap searches
  double auction_s = 0;
  double schedule_s = 0;
  double smoothing_s = 0;  // shortening and smoothing the subtasks' paths
  search::SmoothingStats smoothing;
  // it: searches of the combined roadmap for tasks (one per task, more on
  // auction retries); tmp: MoveRobot motion queries on type roadmaps.
  long motion_queries = 0;
  long graph_searches = 0;  // all graph searches, re-searches after invalid edges included (plan.json: lazy_searches)
  long edge_checks = 0;     // motion edges validated
  // Car types' lattices searched where their sampled layers left hand-off
  // poses unjoined (search/LatticeJoins.hpp): states expanded, seconds.
  long lattice_states = 0;
  double lattice_s = 0;
  std::size_t roadmap_vertices = 0;
  std::size_t roadmap_edges = 0;
  baseline::FfrobStats ffrob;  // Method::ffrob only
  schedule::ScheduleStats schedule;
  double schedule_time_step = 0;  // seconds between the schedule's collision checks
  // No schedule of the scheduled tasks ends earlier (schedule/MakespanBound.hpp).
  schedule::MakespanBound makespan_bound;
  ImprovementStats improvement;  // the improvement loop's candidates (planner/Coordinator.hpp)

  // The sums plan.json, the bench and the printed summary report, defined
  // once: building (Alg. 1 and 2); the paper's planning time (search,
  // auction, smoothing); and that with the schedule.
  double preprocessing_s() const { return templates_s + roadmaps_s; }
  double task_planning_s() const { return search_s + auction_s + smoothing_s; }
  double planning_s() const { return task_planning_s() + schedule_s; }
};

struct PlanResult {
  Status status = Status::solved;
  Method method = Method::it;
  // The tasks this query planned (the scenario's own, or the request's), in order.
  std::vector<scenario::Task> queried;
  std::vector<TaskPlan> tasks;  // one per queried task, in the same order
  schedule::Schedule schedule;  // the solved tasks' execution
  PlanStats stats;
  std::vector<std::string> warnings;  // e.g. placements whose interaction poses are invalid
  // What an online session was told (Session::report as a delay from the
  // planned time to the reported one, robot_down, close), in the order
  // told; plan.json's `faults` when any.
  std::vector<execution::FaultRecord> faults;
};

// Marks queried tasks `from` onwards as cut short by `status` (timeout or
// cancelled), with a message each, and the result with that status: what a
// query, or a build that did not finish, gives for the tasks it never planned.
void mark_unplanned(PlanResult& result, std::size_t from, Status status);
// One such task: `task` of `name`, cut short by `status`.
TaskPlan unplanned_task(int task, const std::string& name, Status status);

}  // namespace itplan::planner
