#include <itplan/graph/Components.hpp>

#include <algorithm>
#include <numeric>

namespace itplan::graph {
namespace {

VertexId find_root(std::vector<VertexId>& parent, VertexId v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
  return v;
}

}  // namespace

std::vector<VertexId> motion_components(const Roadmap& roadmap) {
  std::vector<VertexId> parent(roadmap.num_vertices());
  std::iota(parent.begin(), parent.end(), VertexId{0});
  for (const graph::Edge e : roadmap.edges()) {
    if (!roadmap.usable(e, true)) continue;  // usable motion edges only
    const VertexId a = find_root(parent, roadmap.source(e)), b = find_root(parent, roadmap.target(e));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smaller id stays the root
  }
  for (VertexId v = 0; v < parent.size(); ++v) parent[v] = find_root(parent, v);
  return parent;
}

}  // namespace itplan::graph
