#include <itplan/planner/BuiltRoadmap.hpp>

#include <itplan/Error.hpp>

#include <utility>

namespace itplan::planner {

void BuiltRoadmap::forget() {
  if (!built) return;
  combined.roadmap.rewind(as_built);
  task_nodes.clear();
  lattice_joins.clear();
}

RoadmapLease::RoadmapLease(BuiltRoadmap& built, OnReturn on_return) : built_(&built), on_return_(on_return) {
  if (!built.built) throw UsageError("Planner: build() first");
  if (built.leased)
    throw UsageError("Planner: a Session is open on this planner; its task nodes stay until it is closed");
  built.forget();
  built.leased = true;
}

RoadmapLease::RoadmapLease(RoadmapLease&& other) noexcept
    : built_(std::exchange(other.built_, nullptr)), on_return_(other.on_return_) {}

RoadmapLease::~RoadmapLease() {
  if (!built_) return;
  built_->leased = false;
  if (on_return_ == OnReturn::forget) built_->forget();
}

}  // namespace itplan::planner
