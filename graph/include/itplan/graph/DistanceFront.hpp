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
  double bound(VertexId v) const { return v < d_.size() && d_[v] < radius_ ? d_[v] : radius_; }
  // Whether v was in the roadmap when the front was made.
  bool covers(VertexId v) const { return v < d_.size(); }
  // Whether v is settled (its distance exact).
  bool settled(VertexId v) const { return v < done_.size() && done_[v]; }
  // Every distance found (infinity where not reached), the front given up.
  std::vector<double> take_distances() && { return std::move(d_); }
  // Vertices settled so far.
  long settled_count() const { return settled_count_; }

 private:
  struct Heap;
  const Roadmap* roadmap_;
  EdgeFilter filter_;
  Toward toward_;
  std::vector<double> d_;  // tentative; exact below radius_ and where done_
  std::vector<char> done_;
  std::unique_ptr<Heap> open_;
  double radius_ = 0.0;
  long settled_count_ = 0;
  long popped_ = 0;

  void update_radius();
};

}  // namespace itplan::graph
