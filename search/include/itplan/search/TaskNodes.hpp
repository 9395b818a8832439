// Task start and goal nodes (Section IV-E): a virtual start and goal per task,
// joined by zero-weight task edges to sampled poses, at several headings, of
// every agent type that can stand within `radius` of the task's points. Task
// edges leave the start node and enter the goal node, never the other way.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Prm.hpp>
#include <itplan/scenario/Task.hpp>

#include <memory>
#include <vector>

namespace itplan::search {

struct TaskNodes {
  graph::VertexId start = graph::kNone;
  graph::VertexId goal = graph::kNone;
  graph::VertexId end = graph::kNone;  // the task's vertices are [start, end): its poses come after its goal
  std::vector<int> start_types;        // agent types that can pick the payload up
  std::vector<int> goal_types;         // agent types that can drop it
};

// Poses tried per agent type and task point.
inline constexpr int kTaskPosesPerType = 8;

TaskNodes add_task_nodes(graph::Roadmap& roadmap, int task_index, const scenario::Task& task,
                         const std::vector<geometry::AgentType>& types, const std::vector<geometry::FreeSpace>& spaces,
                         const std::vector<std::unique_ptr<graph::LayerIndex>>& layers, std::size_t k, core::Rng& rng);

// The same for a payload already on a robot that stands at roadmap vertex
// `from` (an online session's payload whose next carrier broke down): the
// start node joins that vertex alone, so that the flow goes on from there
// in its layer; the goal's nodes as add_task_nodes adds them.
TaskNodes add_continuation_nodes(graph::Roadmap& roadmap, int task_index, graph::VertexId from,
                                 const scenario::Task& task, const std::vector<geometry::AgentType>& types,
                                 const std::vector<geometry::FreeSpace>& spaces,
                                 const std::vector<std::unique_ptr<graph::LayerIndex>>& layers, std::size_t k,
                                 core::Rng& rng);

}  // namespace itplan::search
