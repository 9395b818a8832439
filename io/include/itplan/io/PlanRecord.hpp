// plan.json read back as values, for the exports (export/, maps/): each
// robot's trajectory, each subtask with its path and the times its robot
// held the payload, the events, the placements it was planned with.
// Everything is checked against the scenario it claims to be of; what does
// not fit is an io::InputError naming the key path, line and column.
#pragma once

#include <itplan/geometry/Pose2.hpp>
#include <itplan/scenario/Scenario.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::io {

struct PlanRecord {
  struct Sample {
    double t = 0.0;
    geometry::Pose2 pose;
  };
  struct Robot {
    std::string name, type;
    std::vector<Sample> trajectory;  // times from 0, not decreasing
  };
  struct Handoff {
    std::string template_name;
    int placement = -1;  // into `placements`
    double cost = 0.0;
  };
  struct Subtask {
    std::string task;
    int index = 0;  // within its task
    std::string robot, agent_type;
    std::vector<geometry::Pose2> path;
    double duration = 0.0;
    std::optional<Handoff> handoff;  // the one that ends it
    // When its robot held the payload: from the pickup (or the end of the
    // hand-off it received it in) to the start of the hand-off it gives it
    // in (or the dropoff); none when the task was not scheduled.
    std::optional<double> start_time, end_time;
  };
  struct Event {
    double time = 0.0;
    std::string kind, task, robot;  // kind: pickup, handoff, dropoff
    std::optional<std::string> to;  // handoffs: the receiver
    int placement = -1;             // handoffs
    double duration = 0.0;          // handoffs
  };
  struct Placement {
    std::string template_name;
    geometry::Pose2 pose;
  };

  std::string scenario;
  std::optional<std::uint64_t> seed;         // the plan's, when it names one
  std::optional<double> schedule_time_step;  // stats.schedule_time_step, when positive
  std::vector<std::string> tasks;            // the plan's tasks, in plan.json's order
  std::vector<Robot> robots;                 // the schedule's, in plan.json's order
  std::vector<Subtask> subtasks;
  std::vector<Event> events;  // in time order
  std::vector<Placement> placements;
  double makespan = 0.0;
  double horizon = 0.0;  // the last time of any trajectory or event (schedule::horizon)
};

// The record's schedule as the library's own (robots in the record's order,
// tasks indexed into `tasks`), for the facts every reader derives alike
// (schedule/PlanFacts.hpp). An event of a robot or task the record does not
// list keeps index -1.
schedule::Schedule schedule_of(const PlanRecord& record);
// The same with the robots in the scenario's order (its robot indices), a
// robot the record leaves out standing at its start: as the planner's own
// schedules are, for the execution graph and the executor.
schedule::Schedule scenario_schedule_of(const PlanRecord& record, const scenario::Scenario& scenario);

// Throws io::InputError (at `file`, line, column, key path) for text that is
// not plan.json, and for a plan of another scenario: a robot, agent type or
// template it does not have, a sample that is not [t, x, y, theta] of finite
// numbers (coordinates within ±10^6 m, times from 0 that do not go back).
PlanRecord read_plan_record(const scenario::Scenario& scenario, const std::string& text, const std::string& file);

}  // namespace itplan::io
