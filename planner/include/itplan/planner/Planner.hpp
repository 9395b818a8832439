// The library's front door: one planner over one scenario, built in C++ or
// loaded from a file. Build once (templates, tiling and roadmaps, Sections
// IV-A to IV-D of the report), then answer many queries (payloads to move:
// the single search of Section IV-E, the auction of IV-F and the schedule;
// or the FFRob baseline of Section V), each from the robots' starts; forget
// a query and keep the roadmap and every edge verdict learnt so far.
//
//   itplan::planner::Planner planner(std::move(scenario), /*seed=*/7);
//   planner.build();
//   auto result = planner.plan({.tasks = {{"crate", {5, 30}, {95, 30}, 1.0}}});
//   if (result.status == itplan::planner::Status::solved) ... result.schedule.makespan ...
//
// A Planner owns what it plans with by value (the scenario, the free spaces,
// the templates, the combined roadmap), so it may be moved freely; a
// moved-from planner holds nothing, and plan() on it throws UsageError. It is
// not copied (the roadmap may be large); queries on one planner run one at a
// time.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/planner/BuiltRoadmap.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/planner/Status.hpp>
#include <itplan/scenario/Scenario.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace itplan::planner {

// Where a query is, for a progress display: called from the planning thread
// before each task is planned and after each is scheduled.
struct PlanProgress {
  const char* stage = "";  // "planning" (search and auction) or "scheduling"
  int tasks_done = 0;      // scheduled (or given up) so far, in the current order
  int tasks = 0;
  long legs = 0;      // robot legs scheduled so far, give-ways included
  long reorders = 0;  // times the coordinator changed the tasks' priority order
};

struct PlanRequest {
  std::vector<scenario::Task> tasks{};                  // payloads to move; empty: the scenario's own tasks
  double time_limit_s = 0.0;                            // wall-clock limit for this query; 0: none
  Method method = Method::it;                           // or the FFRob baseline
  core::StopCondition stop{};                           // also stops the query (a deadline, a CancelToken)
  std::function<void(const PlanProgress&)> progress{};  // optional
};

class Planner {
 public:
  // Checks the scenario (throws scenario::InvalidScenario with every
  // problem) and builds each agent type's free space.
  Planner(scenario::Scenario scenario, std::uint64_t seed);
  // With the free spaces that check_scenario or the loader built for this
  // scenario (one per agent type, in order), which it does not build again.
  // Throws UsageError when they do not fit or a placement has no pose.
  Planner(scenario::Scenario scenario, std::vector<geometry::FreeSpace> free_spaces, std::uint64_t seed);

  Planner(Planner&&) noexcept = default;
  Planner& operator=(Planner&&) noexcept = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Builds the templates and the combined roadmap: solved, or timeout /
  // cancelled when `stop` ran out first (build() may then be called again).
  // Throws templates::TemplateError for a template that cannot be built.
  // Once built, returns solved at once.
  Status build(const core::StopCondition& stop = {});
  bool built() const { return built_ && built_->built; }

  // Plans and schedules the request's tasks from the robots' starts: robots
  // are free once their earlier work is done, so tasks with different robots
  // run at the same time. Tasks are taken in the request's order first
  // (prioritised planning); when one cannot be scheduled because robots of
  // an earlier task are in its way, it is given priority over that task and
  // the schedule is planned again from there (planner/Coordinator.hpp).
  // When the stop condition ends the query, the tasks not yet scheduled are
  // marked timeout (cancelled).
  // The scenario is never changed. Throws UsageError before build() or
  // while a Session is open on this planner, scenario::InvalidScenario for
  // tasks the scenario's rules reject.
  PlanResult plan(const PlanRequest& request = {});
  // Drops the last query's task nodes; the roadmap and its verdicts stay.
  // plan() does this first, so every query starts from the roadmap as built.
  // UsageError while a Session is open on this planner.
  void forget();
  // The built roadmap for one query context at a time (planner/QueryContext.hpp):
  // a Session holds it while it is open. UsageError before build() or while
  // another lease holds it. The built roadmap stays where it is when the
  // planner is moved, so a lease survives the move.
  RoadmapLease lease(RoadmapLease::OnReturn on_return);

  // UsageError on a moved-from planner, as for everything below.
  const scenario::Scenario& scenario() const { return state().scenario; }
  const std::vector<geometry::FreeSpace>& free_spaces() const { return state().spaces; }
  std::uint64_t seed() const { return state().seed; }
  // The combined roadmap, with the last query's task nodes until forget().
  const graph::Roadmap& roadmap() const { return state().combined.roadmap; }
  // Each robot's start vertex in roadmap(), in the scenario's order (after build()).
  const std::vector<graph::VertexId>& robot_starts() const { return state().combined.anchor_vertices; }
  const std::vector<templates::BuiltTemplate>& built_templates() const { return state().templates; }
  // Task nodes of each task of the last query (none for a task never planned).
  const std::vector<search::TaskNodes>& task_nodes() const { return state().task_nodes; }

 private:
  const BuiltRoadmap& state() const;
  void build_all(const core::StopCondition& stop);
  // Held by pointer so that a lease (an open Session) survives a move of the planner.
  std::unique_ptr<BuiltRoadmap> built_;
};

}  // namespace itplan::planner
