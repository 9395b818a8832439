// A proven lower bound on the makespan: no schedule of the tasks, by this
// planner or any other, ends its last dropoff earlier. It assumes only what
// every plan must obey (docs/formats.md): a robot's pose moves no faster than
// its type's speed, stays in one connected part of its type's free space
// (its terrain minus the obstacles, footprint not taken off, when the
// footprint holds the pose's origin), a payload changes robot only at a
// placed template's interaction poses after both robots are there, taking
// the template's cost, a robot carries one payload at a time, and no payload
// is picked up before its release.
//
// Two bounds, the larger holds:
//   delivery  the latest over tasks of the task's earliest possible dropoff
//             with every robot free at its start and nobody in the way: a
//             label-setting search over the interaction poses in time, the
//             payload going straight between them at its carrier's speed,
//             each hand-off starting once the nearest receiver could be there;
//   workload  for each type, the least carrying and hand-off time its robots
//             must spend over all tasks (each task's cheapest flow for that
//             type), shared out over its robots.
// Straight lines make it loose where ways wind round islands; it is a bound
// for every path in the free space, not only the roadmap's.
// Not in the paper: the yardstick for the schedule's quality.
#pragma once

#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/scenario/Task.hpp>

#include <vector>

namespace itplan::schedule {

struct MakespanBound {
  double value = 0.0;                 // max(delivery, workload)
  double delivery = 0.0;              // the latest task's earliest dropoff
  double workload = 0.0;              // the busiest type's least work per robot
  std::vector<double> task_delivery;  // per task given; infinity where none is possible
};

struct BoundFleet {
  std::vector<int> type;               // per robot
  std::vector<geometry::Pose2> start;  // per robot
};

// The bound for `tasks` in `roadmap` (its interaction vertices and edges are
// the placed templates), with one free space per type.
MakespanBound makespan_lower_bound(const graph::Roadmap& roadmap, const std::vector<geometry::AgentType>& types,
                                   const std::vector<geometry::FreeSpace>& spaces, const BoundFleet& fleet,
                                   const std::vector<scenario::Task>& tasks);

}  // namespace itplan::schedule
