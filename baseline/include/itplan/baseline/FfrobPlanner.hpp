// The task-and-motion planning baseline of Section V: FFRob (Garrett,
// Lozano-Perez and Kaelbling 2014) given the actions MoveRobot, StartTask and
// HandoffTask (HandoffDomain.hpp), searching with FF's heuristic and enforced
// hill climbing (ForwardSearch.hpp). It plans on the same agent-type roadmaps,
// from the same samples, as the Interaction Templates planner; each MoveRobot
// the search tries is a motion query on the robot's type roadmap (lazily
// validated, the answer kept for the rest of the task), with the other robots
// where the state has them as obstacles. Its plan's payload flow becomes
// subtasks with their robots, which the same schedule executes.
// Paper: Section V (the FFRob comparison).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/search/Auction.hpp>
#include <itplan/search/Subtask.hpp>
#include <itplan/search/TaskFlow.hpp>
#include <itplan/search/TaskNodes.hpp>

#include <string>
#include <vector>

namespace itplan::baseline {

struct FfrobStats {
  // MoveRobot conditions checked with a motion query: each pair of
  // configurations once per task, and again for each arrangement of the
  // other robots that blocks the answer.
  long motion_queries = 0;
  long graph_searches = 0;          // the lazy searches those queries ran
  long expanded = 0;                // symbolic states expanded
  long evaluated = 0;               // heuristic evaluations
  long hill_climbing_failures = 0;  // tasks where greedy best-first search took over
  long impossible_moves = 0;        // MoveRobot actions no motion joins (taken out of the heuristic)
};

struct FfrobSettings {
  graph::SearchAlgorithm algorithm = graph::SearchAlgorithm::astar;
  double resolution = 0.1;   // metres between the poses checked against standing robots
  long max_states = 200000;  // symbolic states evaluated before giving up
};

// Plans one task whose task nodes are in `roadmap`, from the fleet's
// positions and free times: a task flow with its robots, as the Interaction
// Templates search gives (its `finish`: the dropoff if the plan's actions ran
// one after another). Throws core::Stopped.
search::TaskFlow plan_task_ffrob(graph::Roadmap& roadmap, const search::TaskNodes& nodes, const search::Fleet& fleet,
                                 const std::vector<geometry::AgentType>& types, graph::EdgeValidator& validator,
                                 const FfrobSettings& settings, FfrobStats& stats,
                                 const core::StopCondition& stop = {});

}  // namespace itplan::baseline
