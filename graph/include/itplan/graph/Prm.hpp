// A probabilistic roadmap (Kavraki, Svestka, Latombe and Overmars, 1996) per
// agent type, built lazily as in Lazy PRM (Bohlin and Kavraki, 2000): edges
// join k nearest neighbours without being checked; a search checks them when
// it first needs them and keeps the verdict.
// Paper: Section IV-C, Alg. 2 (agent-type roadmaps).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/NearestNeighbors.hpp>
#include <itplan/graph/Parallel.hpp>
#include <itplan/graph/PrmSettings.hpp>
#include <itplan/graph/Roadmap.hpp>

#include <optional>
#include <vector>

namespace itplan::graph {

// The vertices of one layer and a nearest-neighbour index over them.
// For a type with a turning radius, "nearest" is by the type's own motion
// (as OMPL's Dubins and Reeds-Shepp spaces measure distance by the curve):
// the members it reaches soonest along its curves, so that a sample is
// joined to poses it can reach by a short curve, not to poses near in
// SE(2) that it reaches only by a loop a narrow passage has no room for.
class LayerIndex {
 public:
  // `by_motion`: rank by that type's motion durations when it has a
  // turning radius (the index keeps its own copy). `free_area`: the layer's
  // free area in m², for a car that cannot reverse (below).
  LayerIndex(const Roadmap& roadmap, std::vector<VertexId> members, double heading_weight,
             const geometry::AgentType* by_motion = nullptr, double free_area = 0.0);

  const std::vector<VertexId>& members() const { return members_; }
  // The up to k members nearest to `pose`, nearest first, without
  // `exclude`. By motion: the k reached soonest from `pose` among the
  // kMotionCandidates x k nearest in position (exact whenever the k-th is
  // reached no later than the farthest of those at full speed in a
  // straight line, a lower bound on any curve's duration). A car that
  // cannot reverse reaches a pose nearer than its turning radius mostly by
  // a loop, so its candidates are also those within two radii (up to as
  // many as the layer's density expects there, at most kMaxMotionCandidates x k).
  std::vector<VertexId> nearest(const geometry::Pose2& pose, std::size_t k, VertexId exclude = kNone) const;

  static constexpr std::size_t kMotionCandidates = 4;
  static constexpr std::size_t kMaxMotionCandidates = 32;

 private:
  std::vector<VertexId> nearest_by_motion(const geometry::Pose2& pose, std::size_t k, long skip) const;

  std::vector<VertexId> members_;
  std::vector<geometry::Pose2> poses_;   // the members' poses, by member index
  std::vector<std::uint32_t> position_;  // member index of a vertex id, kNone if not a member
  NearestNeighbors index_;
  std::optional<geometry::AgentType> by_motion_;
  std::optional<NearestNeighbors> positions_;  // by (x, y) alone, for by_motion_
  std::size_t within_two_radii_ = 0;           // members expected there, for a car that cannot reverse
};

// The heading weight the SE(2) distance uses for a type: its footprint's bounding radius.
double heading_weight(const geometry::AgentType& type);

// Adds `count` valid poses drawn from the free space as roadmap vertices of
// `layer`, in Morton (Z-curve) order of their positions so that vertices near
// in space are near in memory, which is what a search walks. Candidates are
// drawn in order and checked on `threads` threads; the poses, their order
// and the state `rng` is left in are those of one thread drawing until
// `count` are valid (or 1,000 draws in a row fail). Throws
// core::Stopped when `stop` expires.
std::vector<VertexId> add_samples(Roadmap& roadmap, int layer, const geometry::FreeSpace& space, long count,
                                  core::Rng& rng, const core::StopCondition& stop = {},
                                  unsigned threads = default_threads());

// Joins every member to its k nearest members by unchecked motion edges
// (weight: motion duration), skipping pairs already joined. The neighbours
// are found on `threads` threads, the edges added in member order: the same
// roadmap for any number of threads.
void join_k_nearest(Roadmap& roadmap, const LayerIndex& layer, std::size_t k, const geometry::AgentType& type,
                    const core::StopCondition& stop = {}, unsigned threads = default_threads());

// Checks every motion of the roadmap still unchecked whose layer has a free
// space in `spaces` (by layer index), on `threads` threads; what a PRM built
// eagerly (Kavraki et al. 1996) does at construction. Returns how many were
// checked.
std::size_t check_motions(Roadmap& roadmap, const std::vector<const geometry::FreeSpace*>& spaces, double resolution,
                          const core::StopCondition& stop = {}, unsigned threads = default_threads());

// Joins one vertex (not a member) to the k nearest members.
// Motion edges between a and b weighted by the type's motion: one two-way
// motion for a reversible type, two one-way motions for a Dubins car.
// Returns the (first) motion's id.
std::uint32_t add_type_motion(Roadmap& roadmap, const geometry::AgentType& type, VertexId a, VertexId b);

void join_to_layer(Roadmap& roadmap, const LayerIndex& layer, VertexId v, std::size_t k,
                   const geometry::AgentType& type);

}  // namespace itplan::graph
