#include <itplan/search/LatticeJoins.hpp>

#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Components.hpp>

#include <algorithm>
#include <array>

namespace itplan::search {
namespace {

// The vertices of a layer a robot of the type can reach: its robots and the
// interaction vertices they reach.
std::vector<graph::VertexId> staffed_vertices(const graph::Roadmap& roadmap, int type, const Fleet& fleet,
                                              const std::vector<char>& reached) {
  std::vector<graph::VertexId> out;
  for (std::size_t r = 0; r < fleet.type.size(); ++r)
    if (fleet.type[r] == type) out.push_back(fleet.at[r]);
  for (graph::VertexId v = 0; v < roadmap.num_vertices(); ++v) {
    const graph::VertexData& d = roadmap.vertex(v);
    if (d.role == graph::VertexRole::interaction && d.layer == type && reached[v]) out.push_back(v);
  }
  return out;
}

void add_way(graph::Roadmap& roadmap, int type, const geometry::AgentType& agent,
             const std::vector<geometry::Pose2>& poses, graph::VertexId first, graph::VertexId last) {
  graph::VertexId previous = first;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    graph::VertexId next = last;
    if (i + 1 < poses.size()) {
      graph::VertexData data;
      data.layer = type;
      data.pose = poses[i];
      next = roadmap.add_vertex(data);
    }
    const double duration = geometry::motion_duration(agent, poses[i - 1], poses[i]);
    // The search checked every motion of the way.
    const std::uint32_t motion = agent.reversible() ? roadmap.add_motion(previous, next, duration)
                                                    : roadmap.add_one_way_motion(previous, next, duration);
    roadmap.set_verdict(motion, graph::Verdict::valid);
    previous = next;
  }
}

}  // namespace

std::vector<char> reached_by_robots(graph::Roadmap& roadmap, int type, const Fleet& fleet,
                                    graph::EdgeValidator* validator, const core::StopCondition& stop) {
  std::vector<char> reached(roadmap.num_vertices(), 0);
  std::vector<graph::VertexId> todo;
  for (std::size_t r = 0; r < fleet.type.size(); ++r)
    if (fleet.type[r] == type && !reached[fleet.at[r]]) reached[fleet.at[r]] = 1, todo.push_back(fleet.at[r]);
  if (todo.empty()) return {};
  long visits = 0;
  while (!todo.empty()) {
    if (++visits % 1024 == 0) stop.check();
    const graph::VertexId v = todo.back();
    todo.pop_back();
    for (const graph::OutEdge& out : roadmap.out_edges(v)) {
      if (reached[out.target] || !roadmap.usable(out.edge, true)) continue;
      if (validator && !validator->validate(roadmap, out.edge)) continue;
      reached[out.target] = 1;
      todo.push_back(out.target);
    }
  }
  return reached;
}

std::vector<char> leaving_for_another_placement(graph::Roadmap& roadmap, int type,
                                                const std::vector<graph::VertexId>& poses,
                                                graph::EdgeValidator* validator, const core::StopCondition& stop) {
  // The layer's motion edges into each vertex, gathered once.
  std::vector<std::size_t> first(roadmap.num_vertices() + 1, 0);
  const auto ours = [&](graph::Edge e) {
    return roadmap.edge(e).kind == graph::EdgeKind::motion && roadmap.vertex(roadmap.source(e)).layer == type;
  };
  for (const graph::Edge e : roadmap.edges())
    if (ours(e)) ++first[roadmap.target(e) + 1];
  for (std::size_t v = 1; v < first.size(); ++v) first[v] += first[v - 1];
  std::vector<graph::Edge> into(first.back());
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (const graph::Edge e : roadmap.edges())
    if (ours(e)) into[next[roadmap.target(e)]++] = e;
  // Backward from every pose, each vertex learning up to two placements it
  // can drive to: a vertex that leads to two leads to one not its own.
  constexpr int kNoPlacement = -1;
  std::vector<std::array<int, 2>> leads(roadmap.num_vertices(), {kNoPlacement, kNoPlacement});
  std::vector<std::pair<graph::VertexId, int>> todo;
  const auto learn = [&](graph::VertexId v, int placement) {
    auto& l = leads[v];
    if (l[0] == placement || l[1] == placement || l[1] != kNoPlacement) return;
    (l[0] == kNoPlacement ? l[0] : l[1]) = placement;
    todo.emplace_back(v, placement);
  };
  for (const graph::VertexId v : poses) learn(v, roadmap.vertex(v).placement);
  long visits = 0;
  while (!todo.empty()) {
    if (++visits % 1024 == 0) stop.check();
    const auto [v, placement] = todo.back();
    todo.pop_back();
    for (std::size_t i = first[v]; i < first[v + 1]; ++i) {
      const graph::Edge e = into[i];
      if (!roadmap.usable(e, true)) continue;
      const graph::VertexId u = roadmap.source(e);
      const auto& l = leads[u];
      if (l[0] == placement || l[1] == placement || l[1] != kNoPlacement) continue;
      if (validator && !validator->validate(roadmap, e)) continue;
      learn(u, placement);
    }
  }
  std::vector<char> out(roadmap.num_vertices(), 0);
  for (graph::VertexId v = 0; v < roadmap.num_vertices(); ++v) {
    const int own = roadmap.vertex(v).placement;
    out[v] = (leads[v][0] != kNoPlacement && leads[v][0] != own) || (leads[v][1] != kNoPlacement && leads[v][1] != own);
  }
  return out;
}

std::vector<UnjoinedPoses> unjoined_interaction_vertices(graph::Roadmap& roadmap,
                                                         const std::vector<geometry::AgentType>& types,
                                                         const Fleet& fleet, graph::EdgeValidator* validator,
                                                         const core::StopCondition& stop) {
  std::vector<UnjoinedPoses> out(types.size());
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (types[t].holonomic()) continue;
    const int type = static_cast<int>(t);
    const std::vector<char> reached = reached_by_robots(roadmap, type, fleet, validator, stop);
    if (reached.empty()) continue;
    std::vector<graph::VertexId> poses;
    for (graph::VertexId v = 0; v < roadmap.num_vertices(); ++v) {
      const graph::VertexData& d = roadmap.vertex(v);
      if (d.role != graph::VertexRole::interaction || d.layer != type) continue;
      (reached[v] ? poses : out[t].to).push_back(v);
    }
    if (types[t].reversible() || poses.size() < 2) continue;
    const std::vector<char> leaves = leaving_for_another_placement(roadmap, type, poses, validator, stop);
    for (const graph::VertexId v : poses)
      if (!leaves[v]) out[t].from.push_back(v);
  }
  return out;
}

const graph::Lattice& LatticeJoins::lattice(const geometry::FreeSpace& space, int type, double resolution) {
  auto& l = lattices_[type];
  if (!l) l = std::make_unique<graph::Lattice>(space, resolution);
  return *l;
}

namespace {

void record(LatticeVerdicts& verdicts, int placement, graph::LatticeOutcome outcome) {
  if (outcome == graph::LatticeOutcome::found) {
    verdicts.joined.insert(placement);
    verdicts.none.erase(placement);
  } else if (outcome == graph::LatticeOutcome::exhausted) {
    verdicts.exhausted.insert(placement);
  } else if (!verdicts.joined.count(placement) && !verdicts.exhausted.count(placement)) {
    verdicts.none.insert(placement);
  }
}

}  // namespace

LatticeJoins::Outcome LatticeJoins::join(graph::Roadmap& roadmap, const std::vector<geometry::FreeSpace>& spaces,
                                         graph::EdgeValidator& validator, double resolution, const Fleet& fleet,
                                         const core::StopCondition& stop) {
  Outcome outcome;
  std::vector<geometry::AgentType> types;
  for (const auto& space : spaces) types.push_back(space.agent_type());
  // Every motion a robot could drive checked first: a hand-off pose
  // unjoined here is unjoined in the roadmap, not only in its unchecked edges.
  const std::vector<UnjoinedPoses> unjoined = unjoined_interaction_vertices(roadmap, types, fleet, &validator, stop);
  for (std::size_t t = 0; t < unjoined.size(); ++t) {
    const int type = static_cast<int>(t);
    const geometry::AgentType& agent = types[t];
    // Where the robots reach, found again after each way added, and the
    // hand-off poses there: a way is searched to a pose from where they
    // reach, or from a pose to one of another placement.
    std::vector<char> reached;
    std::vector<graph::VertexId> starts, poses;
    const auto refresh = [&] {
      if (!reached.empty()) return;
      reached = reached_by_robots(roadmap, type, fleet, &validator, stop);
      starts = staffed_vertices(roadmap, type, fleet, reached);
      poses.clear();
      for (const auto u : starts)
        if (roadmap.vertex(u).role == graph::VertexRole::interaction) poses.push_back(u);
    };
    const auto search = [&](graph::VertexId v, bool to) {
      if (!searched_.insert({v, to}).second) return;
      refresh();
      if (to && reached[v]) return;  // an earlier way joined it (another pose of the same tile)
      const int placement = roadmap.vertex(v).placement;
      std::vector<graph::VertexId> ends;
      for (const auto u : to ? starts : poses)
        if (to || roadmap.vertex(u).placement != placement) ends.push_back(u);
      std::vector<geometry::Pose2> end_poses;
      for (const auto u : ends) end_poses.push_back(roadmap.vertex(u).pose);
      const graph::Lattice& l = lattice(spaces[t], type, resolution);
      outcome.searched = true;
      LatticeReport& report = reports_[type];
      report.spacing = l.spacing();
      report.headings = l.headings();
      const geometry::Pose2 pose = roadmap.vertex(v).pose;
      const graph::LatticeWay way = to ? l.way_to(end_poses, pose, stop) : l.way_from(pose, end_poses, stop);
      report.states += way.states;
      outcome.states += way.states;
      record(to ? report.to : report.from, placement, way.outcome);
      if (way.outcome != graph::LatticeOutcome::found) return;
      if (to)
        add_way(roadmap, type, agent, way.poses, ends[way.end], v);
      else
        add_way(roadmap, type, agent, way.poses, v, ends[way.end]);
      outcome.added = true;
      reached.clear();
    };
    for (const graph::VertexId v : unjoined[t].to) {
      search(v, true);
      // Arrived by a way of the lattice, a forward-only car needs one on.
      if (!agent.reversible() && reports_[type].to.joined.count(roadmap.vertex(v).placement)) search(v, false);
    }
    for (const graph::VertexId v : unjoined[t].from) search(v, false);
  }
  return outcome;
}

const LatticeReport* LatticeJoins::report(int type) const {
  const auto it = reports_.find(type);
  return it == reports_.end() ? nullptr : &it->second;
}

void LatticeJoins::clear() {
  searched_.clear();
  reports_.clear();
}

}  // namespace itplan::search
