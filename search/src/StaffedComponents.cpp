#include <itplan/search/StaffedComponents.hpp>

#include <algorithm>
#include <numeric>

namespace itplan::search {

graph::VertexId StaffedComponents::root(graph::VertexId v) {
  while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];  // path halving
  return v;
}

void StaffedComponents::join_new_edges(const graph::Roadmap& roadmap) {
  const std::size_t known = parent_.size();
  parent_.resize(roadmap.num_vertices());
  std::iota(parent_.begin() + static_cast<std::ptrdiff_t>(known), parent_.end(), static_cast<graph::VertexId>(known));
  for (auto id = static_cast<std::uint32_t>(edges_seen_); id < roadmap.num_edges(); ++id) {
    const graph::Edge e{id};
    if (!roadmap.usable(e, true)) continue;  // usable motion edges only
    const graph::VertexId a = root(roadmap.source(e)), b = root(roadmap.target(e));
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
}

void StaffedComponents::forbid_unstaffed(graph::Roadmap& roadmap, const std::vector<graph::VertexId>& robot_vertices) {
  // Appends only merge components, so an edge left open before has no
  // endpoint in a component without robots now: only the new edges are checked.
  // Rewound: the edges forbidden then are as they were at its mark.
  if (roadmap.num_vertices() < parent_.size() || roadmap.num_edges() < edges_seen_) forbidden_.clear();
  if (revision_ != roadmap.revision() || roadmap.num_vertices() < parent_.size() || roadmap.num_edges() < edges_seen_) {
    parent_.clear();
    edges_seen_ = 0;
  }
  join_new_edges(roadmap);
  std::vector<char> staffed(roadmap.num_vertices(), 0);
  for (const auto v : robot_vertices) staffed[root(v)] = 1;
  const auto dead = [&](graph::VertexId v) { return roadmap.vertex(v).layer >= 0 && !staffed[root(v)]; };
  std::vector<graph::Edge> doomed;
  for (auto id = static_cast<std::uint32_t>(edges_seen_); id < roadmap.num_edges(); ++id) {
    const graph::Edge e{id};
    if (roadmap.edge(e).kind == graph::EdgeKind::motion || roadmap.edge(e).forbidden) continue;
    if (dead(roadmap.source(e)) || dead(roadmap.target(e))) doomed.push_back(e);
  }
  for (const auto& e : doomed) roadmap.forbid(e);
  forbidden_.insert(forbidden_.end(), doomed.begin(), doomed.end());
  edges_seen_ = roadmap.num_edges();
  revision_ = roadmap.revision();
}

void StaffedComponents::reopen(graph::Roadmap& roadmap) {
  for (const graph::Edge e : forbidden_)
    if (e.id < roadmap.num_edges() && roadmap.edge(e).forbidden) roadmap.allow(e);
  forbidden_.clear();
  parent_.clear();
  edges_seen_ = 0;
  revision_.reset();
}

void StaffedComponents::renumber(const std::vector<std::uint32_t>& to) {
  std::vector<graph::Edge> kept;
  for (const graph::Edge e : forbidden_)
    if (e.id < to.size() && to[e.id] != graph::kNone) kept.push_back({to[e.id]});
  forbidden_ = std::move(kept);
  // As many as were seen and kept: the next call finds the components
  // afresh (the revision moved) and checks only the edges after them.
  std::size_t seen = 0;
  for (std::size_t e = 0; e < edges_seen_ && e < to.size(); ++e) seen += to[e] != graph::kNone;
  edges_seen_ = seen;
}

void forbid_unstaffed_components(graph::Roadmap& roadmap, const std::vector<graph::VertexId>& robot_vertices) {
  StaffedComponents().forbid_unstaffed(roadmap, robot_vertices);
}

}  // namespace itplan::search
