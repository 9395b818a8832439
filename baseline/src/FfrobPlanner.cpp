#include <itplan/baseline/FfrobPlanner.hpp>

#include <itplan/baseline/ForwardSearch.hpp>
#include <itplan/baseline/HandoffDomain.hpp>
#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Components.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace itplan::baseline {
namespace {

// A robot standing still: to the robot that moves, an obstacle (FFRob's movable objects).
struct Standing {
  const geometry::Footprint* footprint;
  geometry::Pose2 pose;
  double radius;
};

// MoveRobot's geometric condition: a path on the robot's type roadmap that is
// valid in the world (lazily validated, asked once per pair of configurations
// and task) and clear of the robots standing elsewhere in the state (asked
// again for each arrangement of them that blocks the first answer).
class MotionQueries {
 public:
  MotionQueries(graph::Roadmap& roadmap, graph::EdgeValidator& validator, const FfrobSettings& settings,
                const std::vector<geometry::AgentType>& types, FfrobStats& stats, const core::StopCondition& stop)
      : roadmap_(roadmap), validator_(validator), settings_(settings), types_(types), stats_(stats), stop_(stop) {
    for (const auto& t : types) radius_.push_back(geometry::bounding_radius(t.footprint));
  }

  double radius(int type) const { return radius_[type]; }

  struct Answer {
    Feasibility feasibility = Feasibility::impossible;
    const graph::Path* path = nullptr;
  };

  // `others[r]`: where robot r stands, kNone for the one that moves.
  Answer find(graph::VertexId from, graph::VertexId to, const std::vector<graph::VertexId>& others,
              const std::vector<int>& robot_types) {
    const graph::Path& free = query(world_, {from, to, {}}, {});
    if (!free.found) return {Feasibility::impossible, nullptr};
    std::vector<Standing> standing;
    for (std::size_t r = 0; r < others.size(); ++r) {
      if (others[r] == graph::kNone) continue;
      const int t = robot_types[r];
      standing.push_back({&types_[t].footprint, roadmap_.vertex(others[r]).pose, radius_[t]});
    }
    const int type = roadmap_.vertex(from).layer;
    if (std::all_of(free.edges.begin(), free.edges.end(),
                    [&](const graph::Edge& e) { return clear(e, type, standing); }))
      return {Feasibility::feasible, &free};
    const graph::Path& around = query(among_, {from, to, others}, standing);
    return {around.found ? Feasibility::feasible : Feasibility::blocked, &around};
  }

 private:
  struct Key {
    graph::VertexId from, to;
    std::vector<graph::VertexId> others;
    auto operator<=>(const Key&) const = default;
  };

  bool clear(const graph::Edge& e, int type, const std::vector<Standing>& standing) const {
    const geometry::Pose2& a = roadmap_.vertex(roadmap_.source(e)).pose;
    const geometry::Pose2& b = roadmap_.vertex(roadmap_.target(e)).pose;
    const long steps = geometry::motion_steps(a, b, radius_[type], settings_.resolution);
    // A car's motion is a curve: its samples, each grown by a resolution's
    // travel (no point of it is farther than that from a sample).
    std::vector<geometry::MotionSample> curve;
    if (!types_[type].holonomic()) curve = geometry::motion_samples(types_[type], a, b, settings_.resolution);
    for (const Standing& s : standing) {
      if (!curve.empty()) {
        for (const auto& c : curve)
          if (!geometry::footprints_apart(
                  types_[type].footprint, c.pose, radius_[type], *s.footprint, s.pose, s.radius,
                  settings_.resolution * (1.0 + radius_[type] / types_[type].kinematics.turning_radius)))
            return false;
        continue;
      }
      // Far from the whole segment: nothing to check.
      const double reach = radius_[type] + s.radius;
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      const double u = len2 > 0 ? std::clamp(((s.pose.x - a.x) * dx + (s.pose.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
      if (std::hypot(a.x + u * dx - s.pose.x, a.y + u * dy - s.pose.y) > reach) continue;
      for (long k = 0; k <= steps; ++k) {
        const geometry::Pose2 p = geometry::interpolate(a, b, static_cast<double>(k) / static_cast<double>(steps));
        if (!geometry::footprints_apart(types_[type].footprint, p, radius_[type], *s.footprint, s.pose, s.radius, 0.0))
          return false;
      }
    }
    return true;
  }

  // A lazy search that, in addition, leaves out the edges found to touch a standing robot.
  const graph::Path& query(std::map<Key, graph::Path>& cache, Key key, const std::vector<Standing>& standing) {
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
    const int type = roadmap_.vertex(key.from).layer;
    const graph::Heuristic h = graph::drive_time_bound(roadmap_, key.to, types_[type].speed);
    ++stats_.motion_queries;
    std::vector<graph::Edge> taken_out;
    graph::Path path;
    for (;;) {
      path = graph::lazy_shortest_path(roadmap_, key.from, key.to, validator_, settings_.algorithm, h,
                                       graph::EdgeFilter{.motion_only = true}, stop_);
      stats_.graph_searches += path.searches;
      if (!path.found) break;
      bool blocked = false;
      for (const graph::Edge& e : path.edges) {
        if (clear(e, type, standing)) continue;
        roadmap_.forbid(e);
        taken_out.push_back(e);
        blocked = true;
      }
      if (!blocked) break;
    }
    for (const graph::Edge& e : taken_out) roadmap_.allow(e);
    return cache.emplace(std::move(key), std::move(path)).first->second;
  }

  graph::Roadmap& roadmap_;
  graph::EdgeValidator& validator_;
  const FfrobSettings& settings_;
  const std::vector<geometry::AgentType>& types_;
  FfrobStats& stats_;
  const core::StopCondition& stop_;
  std::vector<double> radius_;
  std::map<Key, graph::Path> world_;  // the world alone
  std::map<Key, graph::Path> among_;  // the world and the robots standing in it
};

// Where every robot but `mover` stands.
std::vector<graph::VertexId> others_of(std::vector<graph::VertexId> where, int mover) {
  where[mover] = graph::kNone;
  return where;
}

void append(graph::Path& flow, graph::VertexId v, const graph::Edge& e, double weight) {
  flow.vertices.push_back(v);
  flow.edges.push_back(e);
  flow.cost += weight;
}

// The payload's way through the combined roadmap for the symbolic plan's
// actions, as the IT search would return it, each piece with its holder.
search::TaskFlow flow_of(const std::vector<int>& actions, const HandoffDomain& domain, MotionQueries& motions,
                         graph::Roadmap& roadmap, const search::TaskNodes& nodes, const search::Fleet& fleet) {
  search::TaskFlow plan;
  graph::Path flow;
  flow.found = true;
  flow.vertices = {nodes.start};
  std::vector<int> holders;
  int holder = -1;
  std::vector<double> clock = fleet.free_at;
  State state = domain.start;
  for (const int a : actions) {
    const GroundAction& g = domain.actions[a];
    const State before = std::exchange(state, apply_action(state, domain.problem.actions[a]));
    switch (g.kind) {
      case ActionKind::move: {
        const graph::Path& drive =
            *motions.find(g.from, g.to, others_of(domain.positions(before), g.robot), fleet.type).path;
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
  plan.subtasks = search::decompose(roadmap, flow);
  for (std::size_t i = 0; i < plan.subtasks.size(); ++i) plan.subtasks[i].robot = holders.at(i);
  plan.cost = flow.cost;
  return plan;
}

}  // namespace

search::TaskFlow plan_task_ffrob(graph::Roadmap& roadmap, const search::TaskNodes& nodes, const search::Fleet& fleet,
                                 const std::vector<geometry::AgentType>& types, graph::EdgeValidator& validator,
                                 const FfrobSettings& settings, FfrobStats& stats, const core::StopCondition& stop) {
  const HandoffDomain domain = ground_handoff_domain(roadmap, nodes, fleet.type, fleet.at);
  RelaxedPlanHeuristic heuristic(domain.problem);
  MotionQueries motions(roadmap, validator, settings, types, stats, stop);

  // A failed query has found edges invalid until no path was left: the
  // roadmap's components now say which other moves are impossible too.
  auto learn_components = [&] {
    const std::vector<graph::VertexId> component = graph::motion_components(roadmap);
    for (std::size_t a = 0; a < domain.actions.size(); ++a) {
      const GroundAction& g = domain.actions[a];
      if (g.kind != ActionKind::move || heuristic.disabled(static_cast<int>(a))) continue;
      if (component[g.from] == component[g.to]) continue;
      heuristic.disable(static_cast<int>(a));
      ++stats.impossible_moves;
    }
  };
  const ActionCheck check = [&](const State& state, int a) {
    const GroundAction& g = domain.actions[a];
    if (g.kind != ActionKind::move) return Feasibility::feasible;
    // The other robots are movable obstacles: nobody drives onto or through one.
    const std::vector<graph::VertexId> where = domain.positions(state);
    const int t = fleet.type[g.robot];
    const geometry::Pose2& to = roadmap.vertex(g.to).pose;
    for (int o = 0; o < domain.num_robots; ++o) {
      if (o == g.robot) continue;
      const int ot = fleet.type[o];
      if (!geometry::footprints_apart(types[t].footprint, to, motions.radius(t), types[ot].footprint,
                                      roadmap.vertex(where[o]).pose, motions.radius(ot), 0.0))
        return Feasibility::blocked;
    }
    const Feasibility answer = motions.find(g.from, g.to, others_of(where, g.robot), fleet.type).feasibility;
    if (answer == Feasibility::impossible) learn_components();
    return answer;
  };
  const SearchOutcome found = ffrob_search(heuristic, domain.start, check, {settings.max_states, stop});
  stats.expanded += found.expanded;
  stats.evaluated += found.evaluated;
  stats.hill_climbing_failures += found.hill_climbing_failed;

  if (!found.found) {
    search::TaskFlow failed;
    failed.message =
        found.unsolvable
            ? "the task-and-motion planner proved that no sequence of moves, pickups and hand-offs "
              "delivers the payload"
            : "the task-and-motion planner gave up after " + std::to_string(found.evaluated) + " symbolic states";
    return failed;
  }
  search::TaskFlow plan = flow_of(found.plan, domain, motions, roadmap, nodes, fleet);
  plan.solved = true;
  return plan;
}

}  // namespace itplan::baseline
