// Dijkstra from one vertex, settled outwards only as far as a caller needs:
// an auction stops once no robot farther out could win, a detour's guide
// once the leg could not use a vertex farther out. Every vertex nearer than
// radius() has its exact distance; every other one is at least radius()
// away, so bound() is a lower bound everywhere (admissible and consistent
// as an A* heuristic). Grown all the way it is distances_from. Toward the
// source, it is the distances to it, over the edges that lead to it (a car
// that cannot reverse drives another curve back).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/graph/Roadmap.hpp>

#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace itplan::graph {

enum class Toward : std::uint8_t { away, source };

class DistanceFront {
 public:
  DistanceFront(const Roadmap& roadmap, VertexId source, EdgeFilter filter = {}, Toward toward = Toward::away);
  DistanceFront(DistanceFront&&) noexcept;
  DistanceFront& operator=(DistanceFront&&) noexcept;
  ~DistanceFront();

  // Settles every vertex nearer than r. Throws core::Stopped.
  void grow_to(double r, const core::StopCondition& stop = {});
  // Settles the next vertex and returns it; kNone once all it reaches are.
  VertexId settle_next(const core::StopCondition& stop = {});
  // Settles up to and including v (or everything, when it is not reached).
  void settle(VertexId v, const core::StopCondition& stop = {});

  // No vertex left unsettled is nearer than this; infinity once none is left.
  double radius() const { return radius_; }
  // The exact distance where settled, else radius(): a lower bound over the
  // roadmap as the front saw it (vertices added since are not covered).
  double bound(VertexId v) const {
    const double d = v < size_ ? distance(v) : radius_;
    return d < radius_ ? d : radius_;
  }
  // Whether v was in the roadmap when the front was made.
  bool covers(VertexId v) const { return v < size_; }
  // Whether v is settled (its distance exact).
  bool settled(VertexId v) const {
    const Page* p = v < size_ ? pages_[v >> kPageBits].get() : nullptr;
    return p && p->done[v & kPageMask];
  }
  // Every distance found (infinity where not reached), the front given up.
  std::vector<double> take_distances() &&;
  // Vertices settled so far.
  long settled_count() const { return settled_count_; }
  // Bytes its distances hold: the pages it reached, not the whole roadmap.
  std::size_t memory_bytes() const;

 private:
  struct Heap;
  const Roadmap* roadmap_;
  EdgeFilter filter_;
  Toward toward_;
  // Distances by vertex, in pages made when the front first reaches one of
  // theirs: a front that settles a corner of a large roadmap holds that
  // corner only (a session keeps dozens of detour guides, over a roadmap
  // whose detached task nodes keep their ids).
  static constexpr unsigned kPageBits = 9;  // 512 vertices, 4.5 KB
  static constexpr VertexId kPageMask = (VertexId{1} << kPageBits) - 1;
  struct Page {
    double d[1u << kPageBits];  // tentative; exact below radius_ and where done
    char done[1u << kPageBits];
  };
  std::vector<std::unique_ptr<Page>> pages_;
  std::size_t size_ = 0;  // the roadmap's vertices when the front was made
  double distance(VertexId v) const {
    const Page* p = pages_[v >> kPageBits].get();
    return p ? p->d[v & kPageMask] : std::numeric_limits<double>::infinity();
  }
  Page& page(VertexId v);
  std::unique_ptr<Heap> open_;
  double radius_ = 0.0;
  long settled_count_ = 0;
  long popped_ = 0;

  void update_radius();
};

}  // namespace itplan::graph
