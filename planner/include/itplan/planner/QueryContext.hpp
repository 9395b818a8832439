// What a query plans with, a batch plan (Planner::plan) and an online
// session (Session) alike: the leased roadmap, the fleet, one edge
// validator and one scheduler wired the same way (robots stand only where
// the schedule leaves them free, detours for IT, each task's release), the
// steps that plan one task (task nodes, the flow search or the FFRob
// baseline, the auction), the coordinator over a run of tasks, and the
// result's figures. Written once, so a session's replanning and a batch
// plan cannot drift apart.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/planner/BuiltRoadmap.hpp>
#include <itplan/planner/Coordinator.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/planner/Status.hpp>
#include <itplan/schedule/Schedule.hpp>
#include <itplan/search/TaskFlow.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace itplan::planner {

struct PlanProgress;

// One run of the coordinator over some of the query's tasks.
struct CoordinatedRun {
  const std::vector<scenario::Task>* tasks = nullptr;  // every task of the query; the scheduler's indices
  std::vector<int> ids{};                              // those to plan (indices into *tasks), in priority order
  std::vector<std::optional<TaskPlan>> flows{};        // each's flow as searched before, if any (else empty)
  long improvement_iterations = 0;
  std::function<void(const PlanProgress&)> progress{};
  std::vector<char> unavailable{};  // per robot, or empty: robots given no task (CoordinatorOptions)
  std::vector<int> closed{};        // placements no flow of the run may hand over at
  // Per robot, or empty: robots holding a payload that a continued task
  // carries on (QueryContext::continue_from); they take no other task.
  std::vector<char> reserved{};
};

struct CoordinatedOutcome {
  // By position in the run: the plan (task = its index into *tasks), its
  // subtasks as given to the scheduler, and its flow as first searched.
  std::vector<TaskPlan> plans;
  std::vector<std::vector<search::Subtask>> given;
  std::vector<std::optional<TaskPlan>> flows;
  std::vector<int> order;  // positions in the run, in the priority order last tried
  // The schedule before the run and after each task of it, in that order.
  std::vector<schedule::Scheduler::Snapshot> checkpoints;
  long reorders = 0;
  ImprovementStats improvement;
};

class QueryContext {
 public:
  QueryContext(RoadmapLease lease, Method method);

  Method method() const { return method_; }
  const BuiltRoadmap& built() const { return *lease_; }
  schedule::Scheduler& scheduler() { return *scheduler_; }
  const schedule::Scheduler& scheduler() const { return *scheduler_; }
  const std::vector<std::string>& robot_names() const { return robot_names_; }
  // Grows the task nodes to `tasks` tasks (an online session adds tasks).
  void resize_tasks(std::size_t tasks);
  // Whether the task's nodes were taken out of the roadmap (detach);
  // then the next plan of it adds new ones.
  bool renew_detached_nodes(int task);
  // The task's payload is on `robot`, standing at roadmap vertex `at` (an
  // online session's payload whose next carrier broke down for good): its
  // next plan goes on from there, that robot carrying the first part
  // (search::add_continuation_nodes). Its former nodes stay until detached.
  void continue_from(int task, int robot, graph::VertexId at);
  // The task planned from its own start again, with new nodes.
  void start_afresh(int task);
  // The robot the task's payload is on when planned (continue_from); -1: none.
  int carrier_of(int task) const {
    const auto i = static_cast<std::size_t>(task);
    return i < carriers_.size() && carriers_[i] ? carriers_[i]->robot : -1;
  }
  // Takes these vertices (of task nodes no task will search or drive
  // through again) out of every search, and the detour guides that may
  // have crossed them (Roadmap::detach), and drops their edges from the
  // roadmap (Roadmap::compact). Returns each old edge id's new one, for
  // the edge ids the caller holds (subtasks' entries).
  std::vector<std::uint32_t> detach(const std::vector<graph::VertexId>& vertices);
  // Checks every motion of the roadmap now, once, rather than lazily; counted
  // in the result's edge_checks.
  void check_every_motion();

  // Plans and schedules the run's tasks around the schedule as it stands;
  // their times and searches counted in `stats` (schedule_s included).
  CoordinatedOutcome coordinate(CoordinatedRun run, PlanStats& stats, const core::StopCondition& stop);
  // The result's schedule and figures as the context stands: `result.stats`
  // (the build's and the queries' times and counts) completed by the
  // scheduler's, the validator's and the roadmap's, with `reorders`.
  void write_figures(PlanResult& result, long reorders) const;
  // The makespan's lower bound for the tasks the result scheduled.
  schedule::MakespanBound bound_for(const PlanResult& result) const;
  // The subtasks' paths, durations and the task's cost as the schedule drove
  // them (Scheduler::carried_of), where a carrier went round someone.
  void write_carried_paths(TaskPlan& plan) const;

 private:
  // The task's flow and robots by the query's method.
  search::TaskFlow task_flow(const scenario::Task& task, const search::TaskNodes& nodes, search::Fleet& fleet,
                             PlanStats& stats, const core::StopCondition& stop);
  TaskPlan plan_task(const std::vector<scenario::Task>& tasks, int index, search::Fleet& fleet, PlanStats& stats,
                     const core::StopCondition& stop);
  const search::TaskNodes& add_nodes_for(const scenario::Task& task, int index);
  // Regret insertion's rebid for these `tasks`: the auction alone, its time
  // and searches counted in `stats`; empty where the query assigns in task
  // order (the baseline, or `planner.insertion: order`).
  Coordinator::Rebid rebid_for(const std::vector<scenario::Task>& tasks, PlanStats& stats,
                               const core::StopCondition& stop);

  RoadmapLease lease_;
  Method method_;
  std::vector<std::string> robot_names_;
  search::Fleet fleet_;
  // Held by pointer: the scheduler and the fleet's free_to_stand refer to them.
  std::unique_ptr<graph::EdgeValidator> validator_;
  std::unique_ptr<schedule::Scheduler> scheduler_;
  struct Carrier {
    int robot = -1;
    graph::VertexId at = graph::kNone;
  };
  std::vector<std::optional<Carrier>> carriers_;  // by task: continue_from's
  long eager_checks_ = 0;                         // motions check_every_motion() checked
};

// The result's status from its tasks': a stop (timeout or cancelled) first,
// since the query did not finish; else infeasible when any task is proven
// so; else unscheduled, then pending, when any task is; else solved.
Status overall_status(const std::vector<TaskPlan>& tasks);

}  // namespace itplan::planner
