// One task's flow by Interaction Templates (Sections IV-E and IV-F): a single
// lazily validated search of the combined roadmap from the task's start node
// to its goal node, the path cut into subtasks at its interaction edges, and
// an auction that gives each subtask a robot. When the auction cannot staff a
// subtask (its layer component has no robot that reaches it), the edge into
// that subtask is taken out for this task and the roadmap searched again.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/scenario/Task.hpp>
#include <itplan/search/Auction.hpp>
#include <itplan/search/PathSmoothing.hpp>
#include <itplan/search/Subtask.hpp>
#include <itplan/search/TaskNodes.hpp>
#include <itplan/templates/TemplateSpec.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::search {

class LatticeJoins;

// A task's flow with its robots, or why there is none.
struct TaskFlow {
  bool solved = false;
  double cost = 0.0;              // carried durations and hand-off costs of the subtasks' (smoothed) paths
  double roadmap_cost = 0.0;      // the same for the path the search found
  double finish = 0.0;            // the auction's dropoff time, as if no robot were in another's way
  std::vector<Subtask> subtasks;  // robots assigned
  std::string message;            // why not solved
};

struct TaskFlowStats {
  long roadmap_searches = 0;  // searches for a task flow (one per task, more on auction retries)
  long graph_searches = 0;    // every lazy search, re-searches after invalid edges and the auction's included
  double search_s = 0.0;
  double auction_s = 0.0;
  double smoothing_s = 0.0;
  SmoothingStats smoothing;
};

struct TaskFlowQuery {
  const scenario::Task* task = nullptr;
  const TaskNodes* nodes = nullptr;  // the task's nodes, in the roadmap
  const std::vector<geometry::AgentType>* types = nullptr;
  graph::SearchAlgorithm algorithm = graph::SearchAlgorithm::astar;
  // The A* bound's payload speed (payload_speed_bound); none: Dijkstra.
  std::optional<double> payload_speed;
  // The subtasks' paths before the auction (PathSmoothing.hpp), written for
  // each type's free space (none: left as the search's vertices), smoothed
  // with the seed unless `smoothing` is false (the scenario's planner.smoothing).
  const std::vector<geometry::FreeSpace>* spaces = nullptr;
  double resolution = 0.1;
  std::uint64_t smoothing_seed = 0;
  bool smoothing = true;
  // Samples per type's layer (the scenario's planner.samples), for what an
  // infeasible task's message says of a car's sampled layer.
  long samples = 0;
  // What the searches of the car types' lattices found, for the same message; may be null.
  const LatticeJoins* lattice = nullptr;
  // The scenario's templates, which that message names; may be null.
  const std::vector<templates::TemplateSpec>* templates = nullptr;
  // The robot the payload is on already (its nodes from add_continuation_nodes),
  // which alone may carry the first subtask; -1: none.
  int first_carrier = -1;
};

// An upper bound on how fast a payload can travel over the combined roadmap:
// the fastest type, or the longest hand-off jump per second of hand-off cost.
// None when a free hand-off jumps (no bound holds).
std::optional<double> payload_speed_bound(const graph::Roadmap& roadmap, const std::vector<geometry::AgentType>& types);

// Searches, cuts and auctions one task; moves `fleet` along when solved.
// Edges taken out for staffing are allowed again before it returns.
// Throws core::Stopped when `stop` expires.
TaskFlow plan_task_flow(graph::Roadmap& roadmap, const TaskFlowQuery& query, Fleet& fleet,
                        graph::EdgeValidator& validator, TaskFlowStats& stats, const core::StopCondition& stop = {});

}  // namespace itplan::search
