// Decomposition of a task flow into subtasks (Section IV-F): the path through
// the combined roadmap is cut at every interaction edge; each piece is one
// robot's part, carried on one agent type's layer.
#pragma once

#include <itplan/graph/LazySearch.hpp>
#include <itplan/graph/Roadmap.hpp>

#include <optional>
#include <vector>

namespace itplan::search {

struct Handoff {
  int template_index = -1;
  int placement = -1;  // index into the scenario's (resolved) placements
  double cost = 0.0;   // W, seconds
};

struct Subtask {
  int type = -1;
  int robot = -1;  // set by the auction
  // Set before the auction: the only robot that may carry it (one that holds
  // the payload already, an online session's payload on its way); -1: any.
  int carrier = -1;
  std::vector<graph::VertexId> vertices;
  std::vector<geometry::Pose2> path;
  double duration = 0.0;  // sum of the motion edges' weights
  // Set when the schedule carried along another path than the one planned
  // (round a robot in the way): the planned path's duration.
  std::optional<double> planned_duration;
  std::optional<Handoff> handoff;  // to the next subtask; none for the last
  graph::Edge entry;               // the task or interaction edge that leads into it
};

// Cuts a path from a task start node to a task goal node into subtasks.
std::vector<Subtask> decompose(const graph::Roadmap& roadmap, const graph::Path& path);

}  // namespace itplan::search
