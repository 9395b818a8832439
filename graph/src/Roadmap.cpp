#include <itplan/graph/Roadmap.hpp>

namespace itplan::graph {

VertexId Roadmap::add_vertex(const VertexData& data) { return static_cast<VertexId>(boost::add_vertex(data, graph_)); }

std::uint32_t Roadmap::add_motion(VertexId a, VertexId b, double weight) {
  const auto id = static_cast<std::uint32_t>(verdicts_.size());
  verdicts_.push_back(Verdict::unchecked);
  EdgeData data;
  data.kind = EdgeKind::motion;
  data.weight = weight;
  data.motion = id;
  boost::add_edge(a, b, data, graph_);
  boost::add_edge(b, a, data, graph_);
  return id;
}

Edge Roadmap::add_edge(VertexId from, VertexId to, const EdgeData& data) {
  return boost::add_edge(from, to, data, graph_).first;
}

void Roadmap::adopt_verdicts(const Roadmap& later) {
  for (std::size_t m = 0; m < verdicts_.size() && m < later.verdicts_.size(); ++m) verdicts_[m] = later.verdicts_[m];
}

Verdict Roadmap::verdict(const Edge& e) const {
  const EdgeData& d = graph_[e];
  return d.kind == EdgeKind::motion ? verdicts_[d.motion] : Verdict::valid;
}

}  // namespace itplan::graph
