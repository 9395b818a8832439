// Online operation: payloads that arrive while the fleet works. A session
// over a built Planner keeps one schedule that grows as tasks are added at
// a clock that only moves forward. What has happened by the clock is fixed;
// a robot in motion finishes its motion; everything later may be replanned:
// tasks not yet begun are assigned and scheduled again, with the new ones,
// around what is committed.
//
//   itplan::planner::Session session(planner);
//   session.add({{"crate", {5, 30}, {95, 30}, 1.0, 0.0}}, 0.0);
//   session.add({{"drum", {40, 10}, {60, 50}, 1.0, 35.0}}, 35.0);  // while the crate is on its way
//   session.finish();
//   const auto& executed = session.history();  // a plan like Planner::plan's
//
// A task is begun once any motion scheduled for it (the approach to its
// pickup included, or a give-way its legs caused) starts before the clock,
// or one of its events is passed; a begun task keeps its plan, robots and
// legs. So a robot driving when a task arrives keeps that whole leg, and
// the task it drives for keeps its robots. The tasks not begun are planned
// again, with the new ones, around the committed schedule: at most the
// latest 8 scheduled of them, the earlier ones keeping their plans until
// they begin, and without the improvement loop. (The schedule is
// built task after task, each around those before it; where a task not
// begun came before a begun one, the begun ones are scheduled again without
// it, and if that would change anyone's past, it stays committed too.) A
// pickup not yet released is approached just in time, so its robot stays
// free to be given other work until it must leave. Each task's flow is
// searched once, when it is first planned, and auctioned again at each
// replanning (regret insertion, Coordinator.hpp).
// A session runs for hours, so it forgets what can no longer matter, as
// rmf_traffic's cull does: the reservation table drops the motions that
// ended before the earliest clock a task not committed was planned at, and
// the task nodes of committed tasks leave the roadmap (in batches, but
// those a robot stands at). The history keeps everything.
//
// The session also learns what happens (report, robot_down, robot_up,
// close; docs/formats.md section 11): it executes its committed schedule
// under what it was told, by the schedule's execution graph
// (execution/Executor.hpp, policy reorder), so that whoever must wait for a
// late or stopped robot, or a closed dock, waits; that outcome becomes the
// committed schedule, and every task not begun is planned again around it.
// A robot down for good stands where it is, and only those whose way it
// blocks stand too (planner/src/StopsForGood.hpp); it (and a robot held
// with a payload) is given no task and gives way to no one, a closed dock
// takes no hand-off planned while it is closed, and a payload on a robot
// down for good is stranded. A payload that waits at a dock on a robot
// whose next carrier broke down for good goes on from there: the rest of
// its way is planned again, that robot carrying it first.
// Not in the paper (which plans one batch); in the spirit of lifelong
// pickup and delivery (Ma, Li, Kumar and Koenig, AAMAS 2017).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/execution/ExecutionGraph.hpp>
#include <itplan/execution/Faults.hpp>
#include <itplan/geometry/Pose2.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/QueryContext.hpp>
#include <itplan/planner/SessionPast.hpp>
#include <itplan/schedule/Schedule.hpp>
#include <itplan/search/Auction.hpp>

#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace itplan::planner {

// One replanning, as add() timed it.
struct Replanning {
  double now = 0.0;      // the clock it planned at
  int added = 0;         // tasks it added
  int replanned = 0;     // tasks it planned: the added ones and those not begun (the latest 8 scheduled)
  double seconds = 0.0;  // wall time
  // Of which: task searches, the auction's bids and the schedule (as PlanStats).
  double search_s = 0.0, auction_s = 0.0, schedule_s = 0.0;
  long schedule_expansions = 0;  // SIPP states
  long reorders = 0;             // times the coordinator planned the schedule again from an earlier task
  // A fault's execution on the committed schedule (a robot reported late,
  // down for a while, a dock closed), within `seconds`: its execution graph
  // and run; and the robots whose part of the graph came from the session's
  // cache, their trajectories as at the graph before. 0 for other causes,
  // and for a robot down for good (which stands robots, executing no graph).
  double execution_s = 0.0;
  std::size_t graph_reused = 0;
  // What caused it: "tasks" (add), "advance", or what the session was told:
  // "report", "down", "up", "close".
  std::string cause = "tasks";
};

class Session {
 public:
  // Over a built planner (UsageError otherwise), whose built roadmap it
  // leases (Planner::lease): the planner must outlive the session, and its
  // plan() and forget() throw UsageError while the session is open (the
  // session's task nodes live in its roadmap). The session's task nodes go
  // when it ends.
  explicit Session(Planner& planner, Method method = Method::it);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  double clock() const { return clock_; }
  // Moves the clock to `now` and commits what has begun by then. The clock
  // moves forward only, to at most ScenarioLimits::max_time: UsageError,
  // changing nothing, for a `now` before the clock, beyond it, or NaN (as
  // for add()).
  void advance(double now);
  // advance(now), then plans the new tasks with every task not yet begun
  // around what is committed; no robot moves before `now` for them. A task
  // keeps its own release (its service time counts from it), but none is
  // picked up before it. Throws scenario::InvalidScenario, changing
  // nothing, for tasks the scenario's rules reject or a name the session
  // has (paths "tasks[i]", indices into `tasks`). Returns plan().
  const PlanResult& add(std::vector<scenario::Task> tasks, double now, const core::StopCondition& stop = {});
  // What happens while the fleet works. Each moves the clock to `t` (as
  // advance() does; close() keeps the clock), applies what it is told to
  // the committed schedule, plans every task not begun again around it,
  // and returns plan(). Each throws UsageError, changing nothing, for a
  // robot or placement the session does not have, a time before the clock
  // or past ScenarioLimits::max_time, or (below) what cannot be so.
  //
  // The robot is at `pose` at `t`: where it was planned to be at an earlier
  // time, so it is that much late from there on (others wait for it as the
  // execution graph says). Not a pose on its way (farther from it than its
  // footprint's radius), or one from before what the session still holds
  // (what ended before the earliest clock a task not committed was planned
  // at), is a UsageError; a robot on time or early changes nothing, and so
  // does one late by at most late_tolerance().
  const PlanResult& report(int robot, double t, const geometry::Pose2& pose, const core::StopCondition& stop = {});
  // Seconds a report may be late and count as on time: reports sent over a
  // network arrive some milliseconds after the pose was true, and a
  // replanning for each would plan a fleet's every report again. At least
  // the schedule's time step (the default; a negative value is that too);
  // infinite: reports never replan. UsageError for NaN.
  void set_late_tolerance(double seconds);
  double late_tolerance() const;
  // The robot stops where it is at `t` until `until` (for good when none,
  // or infinite). Its tasks not begun go to others; a payload it holds
  // waits with it, and is stranded when it is down for good. UsageError
  // for an `until` not after `t`, or a robot down already.
  const PlanResult& robot_down(int robot, double t, std::optional<double> until, const core::StopCondition& stop = {});
  // The robot, down, works again from `t`: it takes tasks from then (or
  // from the end of the motion it was on, which resumes at the `until` it
  // was reported down with). UsageError for a robot not down, and for one
  // down for good that was not standing idle where it stopped (its
  // interrupted motion, and any payload on it, are not resumed: report a
  // breakdown that will end with its `until`).
  const PlanResult& robot_up(int robot, double t, const core::StopCondition& stop = {});
  // No hand-off may begin at the placement from `from` (from the clock, if
  // earlier) until `until`: hand-offs committed there wait, and those
  // planned while it is closed go elsewhere. UsageError for an `until` not
  // after `from` or not after the clock.
  const PlanResult& close(int placement, double from, double until, const core::StopCondition& stop = {});
  // Robots that are down (until when: infinite for good), by robot; none when up.
  const std::vector<std::optional<double>>& down() const { return down_until_; }
  // Robots given no task: down for good, or held up for good by one that is.
  const std::vector<char>& unavailable() const { return unavailable_; }
  // Every closure told, in the order told (from the clock it was told at).
  const std::vector<execution::Closure>& closures() const { return closures_; }

  // Candidate schedules the improvement loop may make at each replanning
  // (Coordinator.hpp; 0, the default, none: an arrival plans the tasks not
  // begun again anyway). A batch of tasks added at once, before anything
  // happens, plans as well as Planner::plan with the scenario's
  // planner.improvement_iterations.
  void set_improvement_iterations(long iterations) { improvement_iterations_ = iterations; }

  // Commits everything planned: no more tasks will come, or the plan is to be
  // run as it stands. history() is then plan().
  void finish();

  // Every task added so far (in the order added) and the schedule as it
  // stands: what is committed and what is planned after it.
  const PlanResult& plan() const { return plan_; }
  // Grows each time plan() changes (a replanning); the same number, the
  // same plan: what a reader of plan() may keep until it grows.
  std::uint64_t revision() const { return revision_; }
  // The committed part: every committed task with its plan, the others
  // pending ("not begun"), and the trajectories as far as they are
  // committed; with the makespan's lower bound over the committed tasks.
  PlanResult history() const;
  bool committed(int task) const;
  // Each add()'s figures, in order.
  const std::vector<Replanning>& replannings() const { return replannings_; }
  // Trajectory points moved out of the scheduler so far (SessionPast): what
  // no replanning copies or compares any more.
  std::size_t points_moved_out() const { return past_.points(); }

 private:
  // Per task after the committed ones, in order: whether it has begun by `now`.
  std::vector<char> begun(double now) const;
  // Moves the clock and commits what has begun; true when the tasks after
  // the committed ones must be scheduled again (commit_without_idle).
  // Nothing from `keep_from` on leaves the scheduler (a late report's
  // planned time, which the fault is executed from).
  bool commit(double now, double keep_from = std::numeric_limits<double>::infinity());
  // Commits the tasks up to `end` (of those after the committed ones) that
  // have begun, leaving the others among them (from `from` on) to be
  // planned again with the rest; false (nothing changed) when that would
  // change the past.
  bool commit_without_idle(const std::vector<char>& begun, std::size_t from, std::size_t end);
  void check_new(const std::vector<scenario::Task>& tasks) const;
  void check_clock(double now) const;
  // The tasks at order_[from, to), just committed, are never searched or
  // scheduled again: their detour guides and the flows kept to plan them
  // again go, and their task nodes wait to be taken out of the roadmap
  // (detach_task_nodes).
  void retire(std::size_t from, std::size_t to);
  // Takes the waiting task nodes out of the roadmap, in batches, but those
  // a robot stands at or a task not committed drives through.
  void detach_task_nodes();
  // Moves what lies long before the horizon out of the scheduler and the
  // checkpoints (SessionPast::move_out).
  void move_out_past(double horizon);
  // Plans the tasks not begun (the latest kReplanWindow scheduled of them)
  // and the new ones again; returns how many.
  int replan(const core::StopCondition& stop);
  void rebuild_plan();
  // Fault handling (SessionFaults.cpp). Executes the committed schedule
  // under `faults` (what was just told; the closures told before too),
  // from `from` on, and makes that the committed schedule: events moved or
  // dropped, the tasks it leaves undelivered stranded or unscheduled, the
  // robots it leaves stuck for good unavailable.
  void apply(execution::Faults faults, double from);
  // A robot down for good from `t` (detail::stops_for_good): it, and every
  // robot whose way it then blocks, stands for good; a committed task whose
  // payload was not yet picked up is planned again with those not begun,
  // one whose payload is on a robot that stands is stranded or held up.
  void stand_for_good(int robot, double t);
  // Plans every task not yet begun again (after apply), timed as a Replanning.
  const PlanResult& replan_after(const char* cause, std::chrono::steady_clock::time_point t0,
                                 const core::StopCondition& stop);
  void check_robot(int robot, const char* what) const;
  // Each robot's agent type, and their movers (footprints, radii, speeds).
  std::vector<int> robot_types() const;
  std::vector<schedule::Mover> movers() const;
  // The committed schedule, its archived past put back (SessionPast::before).
  schedule::Schedule committed_schedule() const;
  // The task's payload is stranded on the robot, down for good since `since`.
  void strand(int task, int robot, double since);
  // A task whose payload went on from a robot standing with it (stand_for_good):
  // its plan from there with what was carried before, as one plan.
  void merge_done(TaskPlan& plan) const;
  // The costs of merge_done's plan taken back to its plan from there, and
  // the cost of what was carried before (done_).
  void unmerge_done(TaskPlan& plan) const;
  // A part cut where its robot stands, at `at` on its way (the last time it passes there).
  void cut_at(search::Subtask& part, graph::VertexId at) const;
  double done_cost(int task) const;
  // A task whose payload found no way on from the robot it stands on: it
  // waits there, keeping no events, and the robot stands for good.
  void stay_with_carrier(int task);
  // Appends a Replanning timed from t0, with the figures since `before`.
  void record(const char* cause, int added, int replanned, std::chrono::steady_clock::time_point t0,
              const PlanStats& before);
  // The earliest time the scheduler still holds every robot's trajectory from.
  double live_from() const;

  QueryContext context_;
  double clock_ = 0.0;
  std::vector<std::optional<TaskPlan>> flows_;           // by task, as first searched
  std::vector<std::vector<search::Subtask>> scheduled_;  // by task, as last given to the scheduler
  std::vector<double> planned_at_;                       // by task: the clock it was last planned at
  std::vector<graph::VertexId> retired_nodes_;           // committed tasks' roadmap vertices still attached
  std::size_t detached_count_ = 0;                       // roadmap vertices detached so far
  // What the last fault's execution graph found: the next fault compares
  // again only the robots whose live trajectories changed since.
  execution::ExecutionGraphCache graph_cache_;
  Replanning executed_;     // apply()'s execution_s and graph_reused, for record() to take
  SessionPast past_;        // what plan_ and history() put before the scheduler's
  std::vector<int> order_;  // the tasks as last scheduled; the first committed_ are committed
  std::size_t committed_ = 0;
  // checkpoints_[k]: the schedule after the committed tasks and the first k
  // tasks after them (0: the committed schedule).
  std::vector<schedule::Scheduler::Snapshot> checkpoints_;
  PlanStats stats_;
  // The plan as it stands; its `queried` and `tasks` (by task, as last
  // planned) are the session's own, updated in place.
  PlanResult plan_;
  std::vector<Replanning> replannings_;
  std::uint64_t revision_ = 0;
  double late_tolerance_ = 0.0;
  long reorders_ = 0;  // over every replanning
  long improvement_iterations_ = 0;
  std::vector<std::optional<double>> down_until_;  // per robot
  std::vector<double> down_since_;                 // per robot: when it last went down
  std::vector<char> unavailable_;                  // per robot
  std::vector<execution::Closure> closures_;
  // By task, for a payload that went on from the robot it stood on
  // (stand_for_good): the parts carried before, the last that robot's to
  // where it stood; and that robot (-1: none).
  std::vector<std::vector<search::Subtask>> done_;
  std::vector<int> carrier_;
};

}  // namespace itplan::planner
