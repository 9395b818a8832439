// The planning domain FFRob is given in Section V of the report, grounded for
// one task: MoveRobot (between two key configurations of a robot, in one
// component of its type's roadmap), StartTask (pick the payload up at one of
// the task's pickup poses), HandoffTask (two robots at the interaction poses
// of one placement, joined by an interaction edge) and a drop at one of the
// task's drop poses. Key configurations are vertices of the combined roadmap:
// the robots' current poses, the task nodes' pickup and drop poses and the
// placements' interaction poses.
// Paper: Section V (the FFRob baseline: 'MoveRobot', 'StartTask', 'HandoffTask').
#pragma once

#include <itplan/baseline/Strips.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/search/TaskNodes.hpp>

#include <vector>

namespace itplan::baseline {

enum class ActionKind { move, start, handoff, drop };

struct GroundAction {
  ActionKind kind = ActionKind::move;
  int robot = -1;                       // who moves, picks up, drops or gives
  int receiver = -1;                    // hand-offs
  graph::VertexId from = graph::kNone;  // moves: from; others: where `robot` stands
  graph::VertexId to = graph::kNone;    // moves: to; hand-offs: where the receiver stands
  graph::Edge edge{};                   // start and drop: their task edge; hand-off: the interaction edge
};

struct HandoffDomain {
  Problem problem;
  std::vector<GroundAction> actions;  // one per problem action
  State start;
  std::vector<std::vector<graph::VertexId>> configs;  // per robot: its key configurations, ascending

  // Where each robot stands in `state`.
  std::vector<graph::VertexId> positions(const State& state) const;

  // Fact numbering.
  static constexpr Fact kWaiting = 0;  // the payload waits at the task's start
  static constexpr Fact kDelivered = 1;
  Fact held(int robot) const { return 2 + robot; }
  // The robot may give the payload away: it has moved since it last received it.
  Fact ready(int robot) const { return 2 + num_robots + robot; }
  Fact at(int robot, int config) const { return at_base + offsets[robot] + config; }

  int num_robots = 0;
  int at_base = 0;
  std::vector<int> offsets;  // per robot, into its `at` facts
};

// `robot_types[r]` and `robot_at[r]`: robot r's agent type and where it stands.
HandoffDomain ground_handoff_domain(const graph::Roadmap& roadmap, const search::TaskNodes& nodes,
                                    const std::vector<int>& robot_types, const std::vector<graph::VertexId>& robot_at);

}  // namespace itplan::baseline
