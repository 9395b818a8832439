// The Interaction Templates planner, Section IV of the report, end to end:
// build each template once (Alg. 1), tile it at its placements and join the
// tiles with each agent type's PRM (Alg. 2) into the combined roadmap; per
// task, add task nodes, search the combined roadmap once (lazily validated),
// cut the path into subtasks, auction them to robots and schedule the robots'
// motions in time (Schedule.hpp). With Method::tmp the same roadmaps and
// schedule serve the FFRob baseline of Section V instead (tmp/FfrobPlanner.hpp).
#pragma once

#include <itplan/geometry/StopCondition.hpp>
#include <itplan/search/Auction.hpp>
#include <itplan/search/Scenario.hpp>
#include <itplan/search/Schedule.hpp>
#include <itplan/search/Subtask.hpp>
#include <itplan/search/TaskNodes.hpp>
#include <itplan/search/tmp/FfrobPlanner.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::search {

enum class Status { solved, infeasible, timeout };
const char* to_string(Status status);

// How each task's flow and robots are found: one search of the combined
// roadmap and an auction (Interaction Templates), or the FFRob-style
// task-and-motion planner the report compares with.
enum class Method { it, tmp };
const char* to_string(Method method);
std::optional<Method> method_from_string(const std::string& name);

struct TaskPlan {
  int task = -1;
  Status status = Status::infeasible;
  double cost = 0.0;  // sum of the subtasks' durations and hand-off costs
  double estimated_finish = 0.0;  // the auction's dropoff time, as if no robot were in another's way
  std::vector<Subtask> subtasks;
  std::string message;  // why it is infeasible, or that time ran out
};

struct PlanStats {
  double templates_s = 0;  // Alg. 1
  double roadmaps_s = 0;   // tiling, layers (Alg. 2)
  double search_s = 0;     // task nodes and the combined-roadmap searches
  double auction_s = 0;
  double schedule_s = 0;
  // it: searches of the combined roadmap for tasks (one per task, more on
  // auction retries); tmp: MoveRobot motion queries on type roadmaps.
  long motion_queries = 0;
  long lazy_searches = 0;   // all graph searches, re-searches after invalid edges included
  long edge_checks = 0;     // motion edges validated
  std::size_t roadmap_vertices = 0;
  std::size_t roadmap_edges = 0;
  tmp::FfrobStats ffrob;  // Method::tmp only
  ScheduleStats schedule;
  double schedule_time_step = 0;  // seconds between the schedule's collision checks
};

struct PlanResult {
  Status status = Status::solved;
  Method method = Method::it;
  std::vector<TaskPlan> tasks;
  Schedule schedule;  // the solved tasks' execution
  PlanStats stats;
  std::vector<std::string> warnings;  // e.g. placements whose interaction poses are invalid
};

class ItPlanner {
 public:
  // `spaces`: one per agent type, as check_scenario builds them. Every
  // placement must have a pose (automatic ones resolved first).
  ItPlanner(const Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces, std::uint64_t seed);

  // Builds the templates and the combined roadmap: solved, or timeout when
  // `stop` expired first. Throws templates::TemplateError.
  Status setup(const geometry::StopCondition& stop = {});
  // Plans every task in the scenario's order and schedules it after the
  // tasks before it: robots are free once their earlier work is done, so
  // tasks with different robots run at the same time. When `stop` expires,
  // the task under way and the rest are marked timeout.
  PlanResult solve(const geometry::StopCondition& stop = {}, Method method = Method::it);
  // Takes the task nodes and query-specific exclusions of the last solve()
  // out of the combined roadmap; keeps every edge verdict learnt. solve()
  // does this first, so that each call starts from the roadmap as built.
  void forget();

  const graph::Roadmap& roadmap() const { return combined_.roadmap; }
  // Task nodes of each task, valid after solve().
  const std::vector<TaskNodes>& task_nodes() const { return task_nodes_; }

 private:
  void build(const geometry::StopCondition& stop);
  TaskPlan solve_task(int index, Fleet& fleet, EdgeValidator& validator, PlanStats& stats,
                      const geometry::StopCondition& stop);
  TaskPlan solve_task_ffrob(int index, const Fleet& fleet, EdgeValidator& validator, PlanStats& stats,
                            const geometry::StopCondition& stop);
  const TaskNodes& add_nodes_for(int index);
  std::string why_infeasible(const TaskNodes& nodes, const Task& task) const;
  void forbid_unreachable_components();

  const Scenario& scenario_;
  const std::vector<geometry::FreeSpace>& spaces_;
  std::uint64_t seed_;
  std::vector<templates::BuiltTemplate> built_;
  templates::CombinedRoadmap combined_;
  graph::Roadmap::Mark as_built_;  // the combined roadmap as setup() left it
  std::vector<TaskNodes> task_nodes_;
  PlanStats setup_stats_;
  bool ready_ = false;  // setup finished
  std::optional<double> payload_speed_;  // the A* heuristic's speed bound; none without one
};

}  // namespace itplan::search
