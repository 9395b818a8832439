#include <itplan/search/tmp/FfrobPlanner.hpp>

#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/search/tmp/ForwardSearch.hpp>
#include <itplan/search/tmp/HandoffDomain.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace itplan::search::tmp {
namespace {

// MoveRobot's geometric condition: a motion query on the robot's type roadmap,
// asked once per pair of configurations and task.
class MotionQueries {
 public:
  MotionQueries(graph::Roadmap& roadmap, EdgeValidator& validator, SearchAlgorithm algorithm,
                const std::vector<geometry::AgentType>& types, FfrobStats& stats, const geometry::StopCondition& stop)
      : roadmap_(roadmap), validator_(validator), algorithm_(algorithm), types_(types), stats_(stats), stop_(stop) {}

  const Path& find(graph::VertexId from, graph::VertexId to) {
    const auto key = std::make_pair(from, to);
    if (const auto it = answers_.find(key); it != answers_.end()) return it->second;
    const geometry::Pose2 goal = roadmap_.vertex(to).pose;
    const double speed = types_[roadmap_.vertex(from).layer].speed;
    const Heuristic h = [this, goal, speed](graph::VertexId v) {
      const auto& p = roadmap_.vertex(v).pose;
      return std::hypot(p.x - goal.x, p.y - goal.y) / speed;
    };
    Path path = lazy_shortest_path(roadmap_, from, to, validator_, algorithm_, h, EdgeFilter{.motion_only = true}, stop_);
    ++stats_.motion_queries;
    stats_.graph_searches += path.searches;
    return answers_.emplace(key, std::move(path)).first->second;
  }

 private:
  graph::Roadmap& roadmap_;
  EdgeValidator& validator_;
  SearchAlgorithm algorithm_;
  const std::vector<geometry::AgentType>& types_;
  FfrobStats& stats_;
  const geometry::StopCondition& stop_;
  std::map<std::pair<graph::VertexId, graph::VertexId>, Path> answers_;
};

void append(Path& flow, graph::VertexId v, const graph::Edge& e, double weight) {
  flow.vertices.push_back(v);
  flow.edges.push_back(e);
  flow.cost += weight;
}

}  // namespace

FfrobTaskPlan plan_task_ffrob(graph::Roadmap& roadmap, const TaskNodes& nodes, const Fleet& fleet,
                              const std::vector<geometry::AgentType>& types, EdgeValidator& validator,
                              const FfrobSettings& settings, FfrobStats& stats, const geometry::StopCondition& stop) {
  const HandoffDomain domain = ground_handoff_domain(roadmap, nodes, fleet.type, fleet.at);
  RelaxedPlanHeuristic heuristic(domain.problem);
  MotionQueries motions(roadmap, validator, settings.algorithm, types, stats, stop);
  std::vector<double> radius;
  for (const auto& t : types) radius.push_back(geometry::bounding_radius(t.footprint));

  const ActionCheck check = [&](const State& state, int a) {
    const GroundAction& g = domain.actions[a];
    if (g.kind != ActionKind::move) return Feasibility::feasible;
    // The other robots are movable obstacles: nobody drives onto one.
    const std::vector<graph::VertexId> where = domain.positions(state);
    const int t = fleet.type[g.robot];
    const geometry::Pose2& to = roadmap.vertex(g.to).pose;
    for (int o = 0; o < domain.num_robots; ++o) {
      if (o == g.robot) continue;
      const int ot = fleet.type[o];
      if (!geometry::footprints_apart(types[t].footprint, to, radius[t], types[ot].footprint,
                                      roadmap.vertex(where[o]).pose, radius[ot], 0.0))
        return Feasibility::blocked;
    }
    return motions.find(g.from, g.to).found ? Feasibility::feasible : Feasibility::impossible;
  };
  const SearchOutcome found = ffrob_search(heuristic, domain.start, check, {settings.max_states, stop});
  stats.expanded += found.expanded;
  stats.evaluated += found.evaluated;
  stats.hill_climbing_failures += found.hill_climbing_failed;
  stats.impossible_moves += found.disabled;
  stats.restarts += found.restarts;

  FfrobTaskPlan plan;
  if (!found.found) {
    plan.message = found.unsolvable
                       ? "the task-and-motion planner proved that no sequence of moves, pickups and hand-offs "
                         "delivers the payload"
                       : "the task-and-motion planner gave up after " + std::to_string(found.evaluated) +
                             " symbolic states";
    return plan;
  }

  // The payload's way through the combined roadmap, as the IT search would return it.
  Path flow;
  flow.found = true;
  flow.vertices = {nodes.start};
  std::vector<int> holders;
  int holder = -1;
  std::vector<double> clock = fleet.free_at;
  for (const int a : found.plan) {
    const GroundAction& g = domain.actions[a];
    switch (g.kind) {
      case ActionKind::move: {
        const Path& drive = motions.find(g.from, g.to);
        clock[g.robot] += drive.cost;
        if (g.robot != holder) break;
        for (std::size_t i = 0; i < drive.edges.size(); ++i)
          append(flow, drive.vertices[i + 1], drive.edges[i], roadmap.edge(drive.edges[i]).weight);
        break;
      }
      case ActionKind::start:
        append(flow, g.from, g.edge, 0.0);
        holder = g.robot;
        holders.push_back(holder);
        break;
      case ActionKind::handoff: {
        const double w = roadmap.edge(g.edge).weight;
        clock[g.robot] = clock[g.receiver] = std::max(clock[g.robot], clock[g.receiver]) + w;
        append(flow, g.to, g.edge, w);
        holder = g.receiver;
        holders.push_back(holder);
        break;
      }
      case ActionKind::drop:
        append(flow, nodes.goal, g.edge, 0.0);
        plan.finish = clock[g.robot];
        break;
    }
  }
  plan.subtasks = decompose(roadmap, flow);
  for (std::size_t i = 0; i < plan.subtasks.size(); ++i) plan.subtasks[i].robot = holders.at(i);
  plan.cost = flow.cost;
  plan.actions = static_cast<int>(found.plan.size());
  plan.solved = true;
  return plan;
}

}  // namespace itplan::search::tmp
