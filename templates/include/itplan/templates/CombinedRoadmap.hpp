// Tiling (Section IV-B) and the agent-type and combined roadmaps (Alg. 2 and
// Section IV-D of the Interaction Templates report): copies of each built
// template are transformed to its placements and lazily validated; each agent
// type's PRM joins its tiles (and its robots' starts); the layers together
// with the interaction edges form the combined roadmap.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Prm.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/templates/TemplateBuilder.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace itplan::templates {

// A placement with its pose resolved: the template frame's pose in the world.
struct PlacedTemplate {
  int template_index = -1;  // the scenario's template: every built one whose `spec` it is is tiled
  geometry::Pose2 pose;
};

// A pose that must be in a layer, such as a robot's start.
struct AnchorPose {
  int type = -1;
  geometry::Pose2 pose;
};

struct CombinedRoadmapInput {
  const std::vector<geometry::AgentType>* types = nullptr;
  const std::vector<geometry::FreeSpace>* spaces = nullptr;  // one per type
  const std::vector<BuiltTemplate>* templates = nullptr;
  std::vector<PlacedTemplate> placements;
  std::vector<AnchorPose> anchors;  // poses that must be in their layers (robots' starts)
  graph::PrmSettings prm;
  std::uint64_t seed = 0;
  core::StopCondition stop;  // building throws core::Stopped when it expires
};

struct CombinedRoadmap {
  graph::Roadmap roadmap;
  std::vector<graph::VertexId> anchor_vertices;            // one per anchor, in order
  std::vector<std::unique_ptr<graph::LayerIndex>> layers;  // one per type
  // Interaction poses that are invalid in the world, said with the participant
  // and the pose; those placements offer no hand-off to or from them.
  std::vector<std::string> warnings;
};

CombinedRoadmap build_combined_roadmap(const CombinedRoadmapInput& input);

// The world pose of template pose `local` under placement pose `placement`.
inline geometry::Pose2 tile_pose(const geometry::Pose2& placement, const geometry::Pose2& local) {
  return geometry::compose(placement, local);
}

}  // namespace itplan::templates
