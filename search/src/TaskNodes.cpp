#include <itplan/search/TaskNodes.hpp>

#include <cmath>
#include <numbers>

namespace itplan::search {
namespace {

// Valid poses of a type within `radius` of `point`: the point itself at evenly
// spread headings first, then random points of the disc.
std::vector<geometry::Pose2> poses_near(const geometry::FreeSpace& space, const geometry::Point2& point, double radius,
                                        core::Rng& rng) {
  std::vector<geometry::Pose2> out;
  for (int h = 0; h < kTaskPosesPerType; ++h) {
    const geometry::Pose2 p{point.x(), point.y(), geometry::wrap_angle(2 * std::numbers::pi * h / kTaskPosesPerType)};
    if (space.is_valid(p)) out.push_back(p);
  }
  for (int attempt = 0; attempt < 16 * kTaskPosesPerType && static_cast<int>(out.size()) < kTaskPosesPerType;
       ++attempt) {
    const double r = radius * std::sqrt(rng.uniform01());
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const geometry::Pose2 p{point.x() + r * std::cos(a), point.y() + r * std::sin(a),
                            rng.uniform(-std::numbers::pi, std::numbers::pi)};
    if (std::hypot(p.x - point.x(), p.y - point.y()) <= radius && space.is_valid(p)) out.push_back(p);
  }
  return out;
}

}  // namespace

namespace {

// The task's nodes; with `from`, the start joins that vertex alone.
TaskNodes add_nodes(graph::Roadmap& roadmap, int task_index, const scenario::Task& task, graph::VertexId from,
                    const std::vector<geometry::AgentType>& types, const std::vector<geometry::FreeSpace>& spaces,
                    const std::vector<std::unique_ptr<graph::LayerIndex>>& layers, std::size_t k, core::Rng& rng) {
  TaskNodes nodes;
  graph::VertexData data;
  data.task = task_index;
  data.role = graph::VertexRole::task_start;
  data.pose = {task.start.x(), task.start.y(), 0.0};
  if (from != graph::kNone) data.pose = {roadmap.vertex(from).pose.x, roadmap.vertex(from).pose.y, 0.0};
  nodes.start = roadmap.add_vertex(data);
  data.role = graph::VertexRole::task_goal;
  data.pose = {task.goal.x(), task.goal.y(), 0.0};
  nodes.goal = roadmap.add_vertex(data);

  graph::EdgeData task_edge;
  task_edge.kind = graph::EdgeKind::task;
  task_edge.weight = 0.0;
  if (from != graph::kNone) {
    nodes.start_types.push_back(roadmap.vertex(from).layer);
    roadmap.add_edge(nodes.start, from, task_edge);
  }
  for (std::size_t t = 0; t < types.size(); ++t) {
    for (const bool at_start : {true, false}) {
      if (at_start && from != graph::kNone) continue;
      const auto poses = poses_near(spaces[t], at_start ? task.start : task.goal, task.radius, rng);
      if (!poses.empty()) (at_start ? nodes.start_types : nodes.goal_types).push_back(static_cast<int>(t));
      for (const auto& pose : poses) {
        graph::VertexData v;
        v.layer = static_cast<int>(t);
        v.pose = pose;
        const auto id = roadmap.add_vertex(v);
        graph::join_to_layer(roadmap, *layers[t], id, k, types[t]);
        if (at_start)
          roadmap.add_edge(nodes.start, id, task_edge);
        else
          roadmap.add_edge(id, nodes.goal, task_edge);
      }
    }
  }
  nodes.end = static_cast<graph::VertexId>(roadmap.num_vertices());
  return nodes;
}

}  // namespace

TaskNodes add_task_nodes(graph::Roadmap& roadmap, int task_index, const scenario::Task& task,
                         const std::vector<geometry::AgentType>& types, const std::vector<geometry::FreeSpace>& spaces,
                         const std::vector<std::unique_ptr<graph::LayerIndex>>& layers, std::size_t k, core::Rng& rng) {
  return add_nodes(roadmap, task_index, task, graph::kNone, types, spaces, layers, k, rng);
}

TaskNodes add_continuation_nodes(graph::Roadmap& roadmap, int task_index, graph::VertexId from,
                                 const scenario::Task& task, const std::vector<geometry::AgentType>& types,
                                 const std::vector<geometry::FreeSpace>& spaces,
                                 const std::vector<std::unique_ptr<graph::LayerIndex>>& layers, std::size_t k,
                                 core::Rng& rng) {
  return add_nodes(roadmap, task_index, task, from, types, spaces, layers, k, rng);
}

}  // namespace itplan::search
