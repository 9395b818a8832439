// Execution: every robot's timed, collision-free trajectory from
// t = 0, the payload's pickups, hand-offs and dropoffs, and the makespan.
//
// Prioritised planning (Erdmann and Lozano-Perez 1987) with SIPP legs
// (Sipp.hpp): tasks in the coordinator's order (planner/Coordinator.hpp), each
// task's subtasks in flow order;
// each leg is planned around all trajectories planned before it and around
// every robot standing where it last stopped. When the best route meets a
// standing robot (one not holding a hand-off), that robot first moves off
// the route to a place where it can stay, and the route is kept when it then
// meets no one; else the leg goes around it or waits, if that is as quick,
// or is planned again with it moved off; failing that, the leg takes the
// route and the robot dodges it as it comes. A hand-off starts when both
// robots stand at their interaction poses and lasts the template's cost.
// A robot giving way searches its whole roadmap component, outward from
// where it stands, for a pose it can reach in time and stay at. On failure
// the scheduler names the robots in the way, for a coordinator
// (planner/Coordinator.hpp) to plan the task again in another order.
// Paper: Section V (execution time: robots really moving); the method is not the paper's.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/schedule/GuideCache.hpp>
#include <itplan/schedule/Reservations.hpp>
#include <itplan/schedule/Sipp.hpp>
#include <itplan/search/Subtask.hpp>

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace itplan::schedule {

enum class EventKind { pickup, handoff, dropoff };
const char* to_string(EventKind kind);

struct ScheduleEvent {
  double time = 0.0;
  int task = -1;
  EventKind kind = EventKind::pickup;
  int robot = -1;
  int to = -1;            // hand-offs: the receiving robot
  double duration = 0.0;  // hand-offs: the template's cost
  int placement = -1;     // hand-offs
};

struct Schedule {
  std::vector<Trajectory> robots;     // per robot, from t = 0 at its start
  std::vector<ScheduleEvent> events;  // in time order
  double makespan = 0.0;              // the last dropoff
};

// How a robot spends its time in a schedule.
struct RobotUse {
  double moving = 0.0;    // driving
  double handing = 0.0;   // taking part in hand-offs
  double finished = 0.0;  // when it last moves or hands over
  double busy() const { return moving + handing; }
};
RobotUse robot_use(const Schedule& schedule, int robot);

// Why a task was not scheduled, and the robots whose trajectories or
// standing poses were in its way (earliest met first).
struct ScheduleFailure {
  std::string message;
  std::vector<int> blockers;
  int robot = -1;  // whose leg could not be planned
};

// Which way each leg was committed (Scheduler::commit_leg, in the order they are tried).
struct LegWays {
  long clear = 0;        // the route met no one standing about
  long given_way = 0;    // those on it moved off, and then it met no one
  long around = 0;       // a way round them, or waiting, as quick as the route
  long replanned = 0;    // planned again with them moved off, quicker than round
  long slow_around = 0;  // the way round however slow
  long dodged = 0;       // the route, those on it dodging as it came
};

struct ScheduleStats {
  long legs = 0;
  long expansions = 0;
  long give_ways = 0;  // legs of robots that moved aside
  long reorders = 0;   // tasks the coordinator planned again in a new priority order
  LegWays ways;
};

class Scheduler {
 public:
  // `robot_types[r]` and `robot_vertices[r]`: robot r's agent type and start vertex.
  Scheduler(graph::Roadmap& roadmap, const std::vector<geometry::AgentType>& types, std::vector<int> robot_types,
            std::vector<graph::VertexId> robot_vertices, double resolution, graph::EdgeValidator& validator);

  // Where the robot stands once everything scheduled so far is done, and from when.
  graph::VertexId parked_at(int robot) const { return parked_[robot]; }
  double free_at(int robot) const { return reservations_.reserved(robot).end_time(); }
  // The earliest time from `from` on at which the robot could stand at the
  // vertex's pose for `stay` seconds, as the schedule stands (robots parked
  // for good would give way); infinity if never.
  double free_to_stand(int robot, graph::VertexId v, double from, double stay) const;
  // When the task's payload is dropped off; -1 when it is not scheduled.
  double dropoff_of(int task) const;
  // Whether carry legs may leave their subtask's path for the layer's
  // roadmap, to go round or pass robots in the way (on by default; cars
  // along their curves). Off, each carrier drives its subtask's path,
  // waiting where needed.
  void set_detours(bool on) { detours_ = on; }
  // Each task's release time (scenario::Task::release), by task index: no pickup earlier.
  void set_releases(std::vector<double> releases) { releases_ = std::move(releases); }
  // Drops the detour guides kept for legs that end at these subtasks'
  // ends, but those to hand-off places (interaction vertices), which serve
  // every task: for a task that will not be scheduled again (an online
  // session's committed ones), so that the memory serves the next guides.
  void forget_distances_of(const std::vector<search::Subtask>& subtasks);
  // Detour guides kept now.
  std::size_t guides() const { return guides_.size(); }
  // Drops every detour guide, for a roadmap that lost joins (Roadmap::detach).
  void forget_all_distances() { guides_.clear(); }
  // A robot that cannot move (down for good, or held where it stands by
  // one that is): no leg asks it to give way, and it stands in every leg's
  // way as a fixed obstacle.
  void set_immovable(int robot, bool on);
  bool immovable(int robot) const { return immovable_[robot] != 0; }
  // Nothing will be planned before `t` again (an online session's clock
  // when it last replanned): the table forgets the motions that end before
  // it (Reservations::forget_before), which no later leg can meet.
  void forget_before(double t) { reservations_.forget_before(t); }
  // The roadmap vertices each subtask of a scheduled task was driven
  // through while carrying (its path, unless it went round someone); empty
  // when the task is not scheduled.
  std::vector<std::vector<graph::VertexId>> carried_of(int task) const;

  // Adds one task's subtasks (robots assigned) after everything scheduled so
  // far. On failure nothing changes and the reason is returned.
  std::optional<ScheduleFailure> add_task(int task, const std::vector<search::Subtask>& subtasks,
                                          const std::vector<std::string>& robot_names, const core::StopCondition& stop);

  // Everything scheduled so far, to come back to (a coordinator replanning
  // from an earlier point); the statistics keep counting.
  struct Snapshot {
    std::vector<Trajectory> trajectories;
    std::vector<graph::VertexId> parked;
    std::vector<ScheduleEvent> events;
    std::vector<std::pair<int, std::vector<std::vector<graph::VertexId>>>> carried;
  };
  Snapshot save() const;
  void restore(Snapshot snapshot);
  // A snapshot as a schedule: its trajectories, its events in time order, its makespan.
  static Schedule schedule_of(Snapshot snapshot);

  Schedule schedule() const;
  const ScheduleStats& stats() const { return stats_; }
  double time_step() const { return reservations_.time_step(); }

 private:
  struct Failure : ScheduleFailure {
    int hold_index = -1;  // the giver of subtask hold_index must hold until hold_until
    double hold_until = 0.0;
  };

  std::optional<Failure> add_chain(int task, const std::vector<search::Subtask>& subtasks,
                                   const std::vector<double>& hold_until, const std::vector<std::string>& names,
                                   const core::StopCondition& stop);
  // Plans and commits a leg for `robot`; robots in the way give way, except
  // `holding`. `planned_through`: the leg as if those standing about gave way, when
  // the caller has planned it already (its first try).
  LegResult commit_leg(int robot, LegRequest request, int holding, const std::vector<std::string>& names, Failure& why,
                       const core::StopCondition& stop, const LegResult* planned_through = nullptr);
  // Commits the leg and counts the way it was found.
  LegResult committed(int robot, LegResult leg, long& way);
  // The robots standing about that the robot's last leg meets move off it;
  // false, with `why`, when one finds nowhere to go.
  bool let_them_dodge(int robot, const std::vector<char>& soft, const std::vector<std::string>& names, Failure& why,
                      const core::StopCondition& stop);
  // A receiver's leg: it leaves late enough to come to the hand-off just in
  // time (else as commit_leg does).
  LegResult commit_receiving_leg(int robot, const LegRequest& request, int holding,
                                 const std::vector<std::string>& names, Failure& why, const core::StopCondition& stop);
  // Which robots' standing a leg of `robot` may ask to give way: all but
  // itself and the one holding a hand-off for it.
  std::vector<char> standing_aside(int robot, int holding) const;
  // The robots in the way of the leg the robot would take if it were alone.
  std::vector<int> in_the_way_of(int robot, const LegRequest& request, const core::StopCondition& stop);
  // The robots standing on the robot's route move off it, in turn, as far
  // as each finds somewhere to stay (committed).
  void give_way(int robot, const LegResult& route, const std::vector<int>& in_the_way, const core::StopCondition& stop);
  LegRequest request_for(int robot) const;
  // Seconds from vertices to `target` over its layer, for a leg's search
  // (GuideCache::to); null when the robot's carries keep to their paths.
  using Distances = GuideCache::Distances;
  Distances carry_distances(int robot, graph::VertexId target, graph::VertexId from, double reach,
                            const core::StopCondition& stop);
  void commit(int robot, const LegResult& leg);

  graph::Roadmap& roadmap_;
  const std::vector<geometry::AgentType>& types_;
  std::vector<int> robot_types_;
  std::vector<graph::VertexId> parked_;
  graph::EdgeValidator& validator_;
  Reservations reservations_;
  mutable CurveCache curves_;  // shared by every leg's search (request_for hands it out)
  std::vector<ScheduleEvent> events_;
  // (task, the vertices carried through per subtask), in the order scheduled.
  std::vector<std::pair<int, std::vector<std::vector<graph::VertexId>>>> carried_;
  bool detours_ = true;
  std::vector<double> releases_;
  GuideCache guides_{roadmap_};  // carry_distances by target vertex
  ScheduleStats stats_;
  std::vector<char> immovable_;                  // per robot (set_immovable)
  std::vector<geometry::Pose2> handoff_places_;  // every interaction pose of the roadmap
  double largest_radius_ = 0.0;
  double resolution_ = 0.1;
};

// The movers of a fleet: footprints, radii and fastest point speeds.
std::vector<Mover> movers_of(const std::vector<geometry::AgentType>& types, const std::vector<int>& robot_types);

}  // namespace itplan::schedule
