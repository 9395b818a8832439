#include <itplan/baseline/HandoffDomain.hpp>

#include <itplan/graph/Components.hpp>

#include <algorithm>

namespace itplan::baseline {
namespace {

void sort_unique(std::vector<graph::VertexId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

int index_of(const std::vector<graph::VertexId>& sorted, graph::VertexId v) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), v);
  return it != sorted.end() && *it == v ? static_cast<int>(it - sorted.begin()) : -1;
}

}  // namespace

std::vector<graph::VertexId> HandoffDomain::positions(const State& state) const {
  std::vector<graph::VertexId> out(num_robots, graph::kNone);
  for (const Fact f : state) {
    if (f < at_base) continue;
    const int local = f - at_base;
    const int r = static_cast<int>(std::upper_bound(offsets.begin(), offsets.end(), local) - offsets.begin()) - 1;
    out[r] = configs[r][local - offsets[r]];
  }
  return out;
}

HandoffDomain ground_handoff_domain(const graph::Roadmap& roadmap, const search::TaskNodes& nodes,
                                    const std::vector<int>& robot_types, const std::vector<graph::VertexId>& robot_at) {
  const std::vector<graph::VertexId> component = graph::motion_components(roadmap);

  // Candidate key configurations, and the edges that make them pickups and hand-offs.
  std::vector<std::pair<graph::VertexId, graph::Edge>> pickups;
  std::vector<std::pair<graph::VertexId, graph::Edge>> drops;
  std::vector<graph::Edge> interactions;
  for (const graph::OutEdge& o : roadmap.out_edges(nodes.start))
    if (roadmap.usable(o.edge)) pickups.emplace_back(o.target, o.edge);
  for (const graph::Edge e : roadmap.edges()) {
    if (!roadmap.usable(e)) continue;
    if (roadmap.target(e) == nodes.goal) drops.emplace_back(roadmap.source(e), e);
    if (roadmap.edge(e).kind == graph::EdgeKind::interaction) interactions.push_back(e);
  }

  HandoffDomain d;
  const int robots = static_cast<int>(robot_types.size());
  d.num_robots = robots;
  d.at_base = 2 + 2 * robots;
  d.configs.resize(robots);
  for (int r = 0; r < robots; ++r) {
    auto& mine = d.configs[r];
    const graph::VertexId home = component[robot_at[r]];
    auto consider = [&](graph::VertexId v) {
      if (roadmap.vertex(v).layer == robot_types[r] && component[v] == home) mine.push_back(v);
    };
    mine.push_back(robot_at[r]);
    for (const auto& [v, e] : pickups) consider(v);
    for (const auto& [v, e] : drops) consider(v);
    for (const auto& e : interactions) consider(roadmap.source(e)), consider(roadmap.target(e));
    sort_unique(mine);
    d.offsets.push_back(r == 0 ? 0 : d.offsets[r - 1] + static_cast<int>(d.configs[r - 1].size()));
  }
  d.problem.num_facts = d.at_base + (robots == 0 ? 0 : d.offsets.back() + static_cast<int>(d.configs.back().size()));

  auto add = [&](GroundAction ground, Action action) {
    d.actions.push_back(ground);
    d.problem.actions.push_back(std::move(action));
  };
  for (int r = 0; r < robots; ++r) {
    const auto& mine = d.configs[r];
    const int n = static_cast<int>(mine.size());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j)
          add({ActionKind::move, r, -1, mine[i], mine[j]}, {{d.at(r, i)}, {d.at(r, j), d.ready(r)}, {d.at(r, i)}});
    for (const auto& [v, e] : pickups) {
      const int i = index_of(mine, v);
      if (i >= 0)
        add({ActionKind::start, r, -1, v, v, e},
            {{d.at(r, i), HandoffDomain::kWaiting}, {d.held(r)}, {HandoffDomain::kWaiting}});
    }
    for (const auto& [v, e] : drops) {
      const int i = index_of(mine, v);
      if (i >= 0)
        add({ActionKind::drop, r, -1, v, v, e}, {{d.at(r, i), d.held(r)}, {HandoffDomain::kDelivered}, {d.held(r)}});
    }
  }
  for (const auto& e : interactions) {
    const graph::VertexId u = roadmap.source(e), v = roadmap.target(e);
    for (int giver = 0; giver < robots; ++giver) {
      const int i = index_of(d.configs[giver], u);
      if (i < 0) continue;
      for (int receiver = 0; receiver < robots; ++receiver) {
        const int j = receiver == giver ? -1 : index_of(d.configs[receiver], v);
        if (j < 0) continue;
        add({ActionKind::handoff, giver, receiver, u, v, e},
            {{d.held(giver), d.ready(giver), d.at(giver, i), d.at(receiver, j)},
             {d.held(receiver)},
             {d.held(giver), d.ready(receiver)}});
      }
    }
  }
  // Preconditions are looked up through their first fact, so keep each list sorted.
  for (auto& a : d.problem.actions) std::sort(a.pre.begin(), a.pre.end());
  d.problem.goal = {HandoffDomain::kDelivered};

  d.start = {HandoffDomain::kWaiting};
  for (int r = 0; r < robots; ++r) {
    d.start.push_back(d.ready(r));
    d.start.push_back(d.at(r, index_of(d.configs[r], robot_at[r])));
  }
  std::sort(d.start.begin(), d.start.end());
  return d;
}

}  // namespace itplan::baseline
