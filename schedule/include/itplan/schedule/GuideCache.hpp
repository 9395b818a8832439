// The distance fronts that guide carries' detours (schedule/Sipp.hpp), one
// per target vertex, each grown as far as a leg asks and kept for the next
// leg to the same place; all dropped when they would hold more than a bound.
// The scheduler's own cache (schedule/Schedule.hpp).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/graph/DistanceFront.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/search/Subtask.hpp>

#include <cstddef>
#include <memory>
#include <unordered_map>
#include <vector>

namespace itplan::schedule {

class GuideCache {
 public:
  // Shared: the cache may drop a front while a leg still uses it.
  using Distances = std::shared_ptr<graph::DistanceFront>;

  explicit GuideCache(const graph::Roadmap& roadmap) : roadmap_(roadmap) {}

  // Seconds from vertices to `target` over its layer (`toward` as the
  // type's motions reverse or not): exact within twice `reach` (or the
  // distance from `from`, when that is farther) plus a spare, a lower bound beyond.
  Distances to(graph::VertexId target, graph::Toward toward, graph::VertexId from, double reach,
               const core::StopCondition& stop);
  // Drops the fronts toward the subtasks' ends (not hand-off places, which
  // later tasks share): they are not wanted again.
  void forget_ends_of(const std::vector<search::Subtask>& subtasks);
  std::size_t size() const { return fronts_.size(); }
  // Drops every front: the roadmap lost joins they may have crossed (Roadmap::detach).
  void clear() {
    fronts_.clear();
    entries_ = 0;
  }

 private:
  struct Guide {
    Distances front;
    std::size_t entries = 0;  // the roadmap's vertices when it was made
  };
  const graph::Roadmap& roadmap_;
  std::unordered_map<graph::VertexId, Guide> fronts_;
  std::size_t entries_ = 0;
};

}  // namespace itplan::schedule
