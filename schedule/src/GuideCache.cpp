#include <itplan/schedule/GuideCache.hpp>

namespace itplan::schedule {
namespace {

// Distance fronts kept for detours, in vertices (9 bytes each): 288 MiB.
constexpr std::size_t kMaxDistanceEntries = std::size_t{1} << 25;
// How far a carry's detours are guided exactly: a detour that delivers no
// later than the route seldom strays farther from the end than twice the
// route's time; beyond, the front's radius is the (weaker) bound.
constexpr double kDetourReach = 2.0;
constexpr double kDetourReachSpare = 20.0;  // seconds

}  // namespace

GuideCache::Distances GuideCache::to(graph::VertexId target, graph::Toward toward, graph::VertexId from, double reach,
                                     const core::StopCondition& stop) {
  auto it = fronts_.find(target);
  if (it == fronts_.end()) {
    if (entries_ + roadmap_.num_vertices() > kMaxDistanceEntries) {
      fronts_.clear();
      entries_ = 0;
    }
    entries_ += roadmap_.num_vertices();
    Guide guide{
        std::make_shared<graph::DistanceFront>(roadmap_, target, graph::EdgeFilter{.motion_only = true}, toward),
        roadmap_.num_vertices()};
    it = fronts_.emplace(target, std::move(guide)).first;
  }
  graph::DistanceFront& front = *it->second.front;
  if (from != graph::kNone && front.covers(from)) {
    front.settle(from, stop);
    reach = std::max(reach, front.bound(from));
  }
  front.grow_to(kDetourReach * reach + kDetourReachSpare, stop);
  return it->second.front;
}

void GuideCache::forget_ends_of(const std::vector<search::Subtask>& subtasks) {
  for (const search::Subtask& s : subtasks) {
    if (s.vertices.empty()) continue;
    for (const graph::VertexId v : {s.vertices.front(), s.vertices.back()}) {
      const auto it = fronts_.find(v);
      if (it == fronts_.end() || roadmap_.vertex(v).role == graph::VertexRole::interaction) continue;
      entries_ -= it->second.entries;
      fronts_.erase(it);
    }
  }
}

}  // namespace itplan::schedule
