#include <itplan/graph/DistanceFront.hpp>

#include "OpenList.hpp"

#include <algorithm>
#include <iterator>
#include <limits>

namespace itplan::graph {

struct DistanceFront::Heap {
  OpenList list;
};

DistanceFront::DistanceFront(const Roadmap& roadmap, VertexId source, EdgeFilter filter, Toward toward)
    : roadmap_(&roadmap),
      filter_(filter),
      toward_(toward),
      pages_((roadmap.num_vertices() + kPageMask) >> kPageBits),
      size_(roadmap.num_vertices()),
      open_(std::make_unique<Heap>()) {
  page(source).d[source & kPageMask] = 0.0;
  open_->list.push({0.0, source});
  update_radius();
}

DistanceFront::Page& DistanceFront::page(VertexId v) {
  std::unique_ptr<Page>& p = pages_[v >> kPageBits];
  if (!p) {
    p = std::make_unique<Page>();  // done all zero
    std::fill(std::begin(p->d), std::end(p->d), std::numeric_limits<double>::infinity());
  }
  return *p;
}

std::size_t DistanceFront::memory_bytes() const {
  std::size_t bytes = pages_.capacity() * sizeof(pages_[0]);
  for (const auto& p : pages_) bytes += p ? sizeof(Page) : 0;
  return bytes;
}

std::vector<double> DistanceFront::take_distances() && {
  std::vector<double> d(size_, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < pages_.size(); ++i)
    if (pages_[i]) {
      const std::size_t from = i << kPageBits, n = std::min<std::size_t>(std::size_t{1} << kPageBits, size_ - from);
      std::copy(pages_[i]->d, pages_[i]->d + n, d.begin() + static_cast<std::ptrdiff_t>(from));
    }
  pages_.clear();
  return d;
}

DistanceFront::DistanceFront(DistanceFront&&) noexcept = default;
DistanceFront& DistanceFront::operator=(DistanceFront&&) noexcept = default;
DistanceFront::~DistanceFront() = default;

void DistanceFront::update_radius() {
  OpenList& open = open_->list;
  // Stale entries (reached more cheaply since) say nothing about the front.
  while (!open.empty() && open.top().first > distance(open.top().second)) open.pop();
  radius_ = open.empty() ? std::numeric_limits<double>::infinity() : open.top().first;
}

VertexId DistanceFront::settle_next(const core::StopCondition& stop) {
  OpenList& open = open_->list;
  if (open.empty()) return kNone;
  if (++popped_ % 4096 == 0) stop.check();
  // Not a structured binding: clang 14 cannot capture one in a lambda.
  const auto popped = open.pop();
  const double dv = popped.first;
  const VertexId v = popped.second;
  page(v).done[v & kPageMask] = 1;
  ++settled_count_;
  const auto relax = [&](VertexId u, double weight) {
    double& du = page(u).d[u & kPageMask];
    if (dv + weight < du) {
      du = dv + weight;
      open.push({du, u});
    }
  };
  for (const auto [u, e, weight] : roadmap_->out_edges(v)) {
    // Vertices added since the front was made are not its to settle.
    if (u >= size_) continue;
    if (toward_ == Toward::away) {
      if (roadmap_->usable(e, filter_.motion_only)) relax(u, weight);
      continue;
    }
    // The edge into v from this neighbour (motions are added both ways, so
    // each in-neighbour is also an out-neighbour; a layer joins two vertices
    // by one motion): most often added just after or before the edge out,
    // else looked for among u's.
    bool paired = false;
    for (const std::uint32_t id : {e.id + 1, e.id - 1}) {
      const Edge back{id};
      if (id >= roadmap_->num_edges() || roadmap_->source(back) != u || roadmap_->target(back) != v) continue;
      if (roadmap_->usable(back, filter_.motion_only)) relax(u, roadmap_->edge(back).weight);
      paired = true;
      break;
    }
    if (paired) continue;
    for (const auto [w, back, back_weight] : roadmap_->out_edges(u))
      if (w == v && roadmap_->usable(back, filter_.motion_only)) relax(u, back_weight);
  }
  update_radius();
  return v;
}

void DistanceFront::grow_to(double r, const core::StopCondition& stop) {
  while (radius_ < r) settle_next(stop);
}

void DistanceFront::settle(VertexId v, const core::StopCondition& stop) {
  if (settled(v)) return;
  for (VertexId u = settle_next(stop); u != kNone && u != v;) u = settle_next(stop);
}

}  // namespace itplan::graph
