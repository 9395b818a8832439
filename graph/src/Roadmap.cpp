#include <itplan/graph/Roadmap.hpp>

#include <itplan/Error.hpp>

#include <algorithm>

namespace itplan::graph {

VertexId Roadmap::add_vertex(const VertexData& data) {
  vertices_.push_back(data);
  out_.emplace_back();
  return static_cast<VertexId>(vertices_.size() - 1);
}

std::uint32_t Roadmap::add_motion(VertexId a, VertexId b, double weight) {
  const std::uint32_t id = add_one_way_motion(a, b, weight);
  EdgeData data = edges_.back();
  add_edge(b, a, data);
  return id;
}

std::uint32_t Roadmap::add_one_way_motion(VertexId a, VertexId b, double weight) {
  const auto id = static_cast<std::uint32_t>(verdicts_.size());
  verdicts_.push_back(Verdict::unchecked);
  EdgeData data;
  data.kind = EdgeKind::motion;
  data.weight = weight;
  data.motion = id;
  motion_edges_.push_back(add_edge(a, b, data).id);
  return id;
}

Edge Roadmap::add_edge(VertexId from, VertexId to, const EdgeData& data) {
  const Edge e{static_cast<std::uint32_t>(edges_.size())};
  edges_.push_back(data);
  sources_.push_back(from);
  targets_.push_back(to);
  flags_.push_back(
      static_cast<std::uint8_t>((data.forbidden ? kForbidden : 0) | (data.kind != EdgeKind::motion ? kNotMotion : 0)));
  out_[from].push_back({to, e, data.weight});
  return e;
}

void Roadmap::reserve(std::size_t vertices, std::size_t edges, std::size_t motions) {
  vertices_.reserve(vertices);
  out_.reserve(vertices);
  edges_.reserve(edges);
  sources_.reserve(edges);
  targets_.reserve(edges);
  flags_.reserve(edges);
  verdicts_.reserve(motions);
  motion_edges_.reserve(motions);
}

bool Roadmap::joined(VertexId a, VertexId b) const {
  return std::any_of(out_[a].begin(), out_[a].end(), [&](const OutEdge& o) { return o.target == b; });
}

Verdict Roadmap::verdict(Edge e) const {
  const EdgeData& d = edges_[e.id];
  return d.kind == EdgeKind::motion ? verdicts_[d.motion] : Verdict::valid;
}

void Roadmap::set_verdict(std::uint32_t motion, Verdict v) {
  verdicts_.at(motion) = v;
  const std::uint32_t first = motion_edges_[motion];
  if (first == kNone) return;  // its edges were dropped (compact)
  // The way back, if the motion has one, is the next edge.
  const bool two_way = first + 1 < edges_.size() && edges_[first + 1].motion == motion;
  for (std::uint32_t e = first; e <= first + (two_way ? 1u : 0u); ++e) {
    const std::uint8_t was = flags_[e];
    if (v == Verdict::invalid)
      flags_[e] |= kInvalid;
    else
      flags_[e] &= static_cast<std::uint8_t>(~kInvalid);
    if (flags_[e] != was) ++revision_;
  }
}

void Roadmap::forbid(Edge e) {
  edges_[e.id].forbidden = true;
  if (edges_[e.id].kind == EdgeKind::motion && !(flags_[e.id] & kForbidden)) ++revision_;
  flags_[e.id] |= kForbidden;
}

void Roadmap::allow(Edge e) {
  edges_[e.id].forbidden = false;
  if (flags_[e.id] & kForbidden) ++revision_;
  flags_[e.id] &= static_cast<std::uint8_t>(~kForbidden);
}

Roadmap::Mark Roadmap::mark() const {
  Mark m{vertices_.size(), edges_.size(), verdicts_.size(), {}, compacted_from_.size()};
  for (std::uint32_t e = 0; e < edges_.size(); ++e)
    if (edges_[e].forbidden) m.forbidden.push_back(e);
  return m;
}

void Roadmap::rewind(const Mark& m) {
  for (std::size_t c = m.compactions; c < compacted_from_.size(); ++c)
    if (compacted_from_[c] < m.edges)
      throw UsageError("Roadmap::rewind: edges before the mark were dropped since (compact)");
  // Out-lists are in edge order: the edges since the mark are at their ends.
  for (std::size_t e = m.edges; e < edges_.size(); ++e) {
    auto& out = out_[sources_[e]];
    while (!out.empty() && out.back().edge.id >= m.edges) out.pop_back();
  }
  vertices_.resize(m.vertices);
  out_.resize(m.vertices);
  if (detached_.size() > m.vertices) detached_.resize(m.vertices);
  edges_.resize(m.edges);
  sources_.resize(m.edges);
  targets_.resize(m.edges);
  flags_.resize(m.edges);
  verdicts_.resize(m.motions);
  motion_edges_.resize(m.motions);
  for (std::uint32_t e = 0; e < edges_.size(); ++e) allow(Edge{e});
  for (const std::uint32_t e : m.forbidden) forbid(Edge{e});
  ++revision_;
}

void Roadmap::detach(const std::vector<VertexId>& vertices) {
  if (vertices.empty()) return;
  detached_.resize(vertices_.size(), 0);
  for (const VertexId v : vertices) detached_.at(v) = 1;
  // Every edge with a detached end, whichever way it points (a car's
  // motions may go one way only): out of its source's list, and flagged.
  std::vector<char> touched(vertices_.size(), 0);
  for (std::size_t e = 0; e < edges_.size(); ++e)
    if (detached_[sources_[e]] || detached_[targets_[e]]) {
      flags_[e] |= kDetached;
      touched[sources_[e]] = 1;
    }
  for (std::size_t v = 0; v < out_.size(); ++v) {
    if (!touched[v]) continue;
    if (detached_[v]) {
      std::vector<OutEdge>().swap(out_[v]);
      continue;
    }
    std::erase_if(out_[v], [&](const OutEdge& o) { return detached_[o.target] != 0; });
  }
  ++revision_;  // joins are lost: what was derived from connectivity is out of date
}

std::vector<std::uint32_t> Roadmap::compact() {
  std::vector<std::uint32_t> to(edges_.size(), kNone);
  std::uint32_t next = 0;
  for (std::uint32_t e = 0; e < edges_.size(); ++e) {
    if (flags_[e] & kDetached) continue;
    to[e] = next;
    if (next != e) {
      edges_[next] = edges_[e];
      sources_[next] = sources_[e];
      targets_[next] = targets_[e];
      flags_[next] = flags_[e];
    }
    ++next;
  }
  if (next == edges_.size()) return to;
  const auto first = static_cast<std::uint32_t>(std::find(to.begin(), to.end(), kNone) - to.begin());
  compacted_from_.push_back(first);
  const auto shrink = [next](auto& v) {
    v.resize(next);
    v.shrink_to_fit();  // the point: the memory goes back
  };
  shrink(edges_);
  shrink(sources_);
  shrink(targets_);
  shrink(flags_);
  // Detached edges are in no out-list any more (detach took them out).
  for (auto& out : out_)
    for (auto& o : out) o.edge.id = to[o.edge.id];
  for (auto& m : motion_edges_)
    if (m != kNone) m = to[m];
  ++revision_;
  return to;
}

std::size_t Roadmap::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + vertices_.size() * sizeof(VertexData) +
                      out_.size() * sizeof(std::vector<OutEdge>) + edges_.size() * sizeof(EdgeData) +
                      (sources_.size() + targets_.size()) * sizeof(VertexId) + flags_.size() +
                      verdicts_.size() * sizeof(Verdict) + motion_edges_.size() * sizeof(std::uint32_t);
  for (const auto& o : out_) bytes += o.capacity() * sizeof(OutEdge);  // each its own allocation
  return bytes;
}

}  // namespace itplan::graph
