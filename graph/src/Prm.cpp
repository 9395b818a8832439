#include <itplan/graph/Prm.hpp>

#include <itplan/geometry/Motion.hpp>

#include <algorithm>

namespace itplan::graph {
namespace {

std::vector<geometry::Pose2> poses_of(const Roadmap& roadmap, const std::vector<VertexId>& ids) {
  std::vector<geometry::Pose2> out;
  out.reserve(ids.size());
  for (const VertexId v : ids) out.push_back(roadmap.vertex(v).pose);
  return out;
}

}  // namespace

LayerIndex::LayerIndex(const Roadmap& roadmap, std::vector<VertexId> members, double weight)
    : members_(std::move(members)), index_(poses_of(roadmap, members_), weight) {
  position_.assign(roadmap.num_vertices(), kNone);
  for (std::uint32_t i = 0; i < members_.size(); ++i) position_[members_[i]] = i;
}

std::vector<VertexId> LayerIndex::nearest(const geometry::Pose2& pose, std::size_t k, VertexId exclude) const {
  const long skip = exclude < position_.size() && position_[exclude] != kNone ? position_[exclude] : -1;
  std::vector<VertexId> out;
  for (const std::uint32_t i : index_.nearest(pose, k, skip)) out.push_back(members_[i]);
  return out;
}

double heading_weight(const geometry::AgentType& type) { return geometry::bounding_radius(type.footprint); }

std::vector<VertexId> add_samples(Roadmap& roadmap, int layer, const geometry::FreeSpace& space, long count,
                                  geometry::Rng& rng, const geometry::StopCondition& stop) {
  std::vector<VertexId> out;
  out.reserve(count);
  for (long i = 0; i < count; ++i) {
    if (i % 256 == 255) stop.check();
    const auto pose = space.sample_valid_pose(rng);
    if (!pose) break;  // no free area, or a footprint that fits almost nowhere
    VertexData data;
    data.layer = layer;
    data.pose = *pose;
    data.role = VertexRole::roadmap;
    out.push_back(roadmap.add_vertex(data));
  }
  return out;
}

void join_k_nearest(Roadmap& roadmap, const LayerIndex& layer, std::size_t k, const geometry::AgentType& type,
                    const geometry::StopCondition& stop) {
  std::size_t joined_count = 0;
  for (const VertexId v : layer.members()) {
    if (++joined_count % 256 == 0) stop.check();
    join_to_layer(roadmap, layer, v, k, type);
  }
}

void join_to_layer(Roadmap& roadmap, const LayerIndex& layer, VertexId v, std::size_t k,
                   const geometry::AgentType& type) {
  const geometry::Pose2 pose = roadmap.vertex(v).pose;
  for (const VertexId u : layer.nearest(pose, k, v)) {
    if (u == v || roadmap.joined(v, u)) continue;
    roadmap.add_motion(v, u, geometry::motion_duration(type, pose, roadmap.vertex(u).pose));
  }
}

}  // namespace itplan::graph
