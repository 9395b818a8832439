// A probabilistic roadmap (Kavraki, Svestka, Latombe and Overmars, 1996) per
// agent type, built lazily as in Lazy PRM (Bohlin and Kavraki, 2000): edges
// join k nearest neighbours without being checked; a search checks them when
// it first needs them and keeps the verdict.
// Paper: Section IV-C, Alg. 2 (agent-type roadmaps).
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/StopCondition.hpp>
#include <itplan/graph/NearestNeighbors.hpp>
#include <itplan/graph/PrmSettings.hpp>
#include <itplan/graph/Roadmap.hpp>

#include <vector>

namespace itplan::graph {

// The vertices of one layer and a nearest-neighbour index over them.
class LayerIndex {
 public:
  LayerIndex(const Roadmap& roadmap, std::vector<VertexId> members, double heading_weight);

  const std::vector<VertexId>& members() const { return members_; }
  // The up to k members nearest to `pose`, nearest first, without `exclude`.
  std::vector<VertexId> nearest(const geometry::Pose2& pose, std::size_t k, VertexId exclude = kNone) const;

 private:
  std::vector<VertexId> members_;
  std::vector<std::uint32_t> position_;  // member index of a vertex id, kNone if not a member
  NearestNeighbors index_;
};

// The heading weight the SE(2) distance uses for a type: its footprint's bounding radius.
double heading_weight(const geometry::AgentType& type);

// Adds `count` valid poses drawn from the free space as roadmap vertices of
// `layer`. Throws geometry::TimeLimitReached when `stop` expires.
std::vector<VertexId> add_samples(Roadmap& roadmap, int layer, const geometry::FreeSpace& space, long count,
                                  geometry::Rng& rng, const geometry::StopCondition& stop = {});

// Joins every member to its k nearest members by unchecked motion edges
// (weight: motion duration), skipping pairs already joined.
void join_k_nearest(Roadmap& roadmap, const LayerIndex& layer, std::size_t k, const geometry::AgentType& type,
                    const geometry::StopCondition& stop = {});

// Joins one vertex (not a member) to the k nearest members.
void join_to_layer(Roadmap& roadmap, const LayerIndex& layer, VertexId v, std::size_t k,
                   const geometry::AgentType& type);

}  // namespace itplan::graph
