#include <itplan/search/Subtask.hpp>

namespace itplan::search {

std::vector<Subtask> decompose(const graph::Roadmap& roadmap, const graph::Path& path) {
  std::vector<Subtask> out;
  // vertices: [task start, layer vertices..., task goal]; edges between them.
  for (std::size_t i = 0; i + 1 < path.vertices.size(); ++i) {
    const graph::Edge& e = path.edges[i];
    const graph::EdgeData& d = roadmap.edge(e);
    const graph::VertexId next = path.vertices[i + 1];
    if (d.kind == graph::EdgeKind::motion) {
      out.back().vertices.push_back(next);
      out.back().path.push_back(roadmap.vertex(next).pose);
      out.back().duration += d.weight;
      continue;
    }
    if (d.kind == graph::EdgeKind::interaction) out.back().handoff = Handoff{d.template_index, d.placement, d.weight};
    if (roadmap.vertex(next).role == graph::VertexRole::task_goal) break;
    Subtask s;
    s.type = roadmap.vertex(next).layer;
    s.vertices = {next};
    s.path = {roadmap.vertex(next).pose};
    s.entry = e;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace itplan::search
