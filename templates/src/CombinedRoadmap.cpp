#include <itplan/templates/CombinedRoadmap.hpp>

#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Prm.hpp>

#include <algorithm>

namespace itplan::templates {

CombinedRoadmap build_combined_roadmap(const CombinedRoadmapInput& in) {
  const auto& types = *in.types;
  const auto& spaces = *in.spaces;
  CombinedRoadmap out;
  graph::Roadmap& roadmap = out.roadmap;
  std::vector<std::vector<graph::VertexId>> members(types.size());

  // Tiles: each participant's roadmap, transformed; vertices invalid in the
  // world are dropped, edges among the rest are left for the search to check.
  // Every variant of the placed template (one per choice of its
  // participants' types) is tiled at the placement.
  for (std::size_t p = 0; p < in.placements.size(); ++p)
    for (const BuiltTemplate& t : *in.templates) {
      const PlacedTemplate& placed = in.placements[p];
      if (t.spec != static_cast<std::size_t>(placed.template_index)) continue;
      std::vector<graph::VertexId> interaction;  // per participant, kNone if its pose is invalid
      for (std::size_t j = 0; j < t.participants.size(); ++j) {
        const ParticipantRoadmap& part = t.participants[j];
        const geometry::FreeSpace& space = spaces[part.type];
        std::vector<graph::VertexId> ids(part.poses.size(), graph::kNone);
        for (std::size_t k = 0; k < part.poses.size(); ++k) {
          const geometry::Pose2 pose = tile_pose(placed.pose, part.poses[k]);
          if (!space.is_valid(pose)) {
            if (k == part.goal) {
              std::string warning = "placement " + std::to_string(p) + " (" + t.name +
                                    "): the interaction pose of participant " + std::to_string(j) + " (" +
                                    types[part.type].name + ") at " + geometry::to_string(pose) +
                                    " is invalid: " + space.explain(pose) + "; no hand-off there";
              // A participant's type in several variants: said once.
              if (std::find(out.warnings.begin(), out.warnings.end(), warning) == out.warnings.end())
                out.warnings.push_back(std::move(warning));
            }
            continue;
          }
          graph::VertexData data;
          data.layer = part.type;
          data.pose = pose;
          data.role = k == part.goal ? graph::VertexRole::interaction : graph::VertexRole::template_vertex;
          data.template_index = placed.template_index;
          data.placement = static_cast<int>(p);
          data.participant = static_cast<int>(j);
          ids[k] = roadmap.add_vertex(data);
          members[part.type].push_back(ids[k]);
        }
        for (const auto& [a, b] : part.edges) {
          if (ids[a] == graph::kNone || ids[b] == graph::kNone) continue;
          graph::add_type_motion(roadmap, types[part.type], ids[a], ids[b]);
        }
        interaction.push_back(ids[part.goal]);
      }
      for (std::size_t i = 0; i < interaction.size(); ++i) {
        for (std::size_t j = 0; j < interaction.size(); ++j) {
          if (i == j || interaction[i] == graph::kNone || interaction[j] == graph::kNone) continue;
          graph::EdgeData e;
          e.kind = graph::EdgeKind::interaction;
          e.weight = t.handoff_cost;
          e.template_index = placed.template_index;
          e.placement = static_cast<int>(p);
          roadmap.add_edge(interaction[i], interaction[j], e);
        }
      }
    }

  // Anchors (robots' starts) must be valid; the caller has checked them.
  for (const AnchorPose& s : in.anchors) {
    graph::VertexData data;
    data.layer = s.type;
    data.pose = s.pose;
    const auto v = roadmap.add_vertex(data);
    out.anchor_vertices.push_back(v);
    members[s.type].push_back(v);
  }

  // Alg. 2: each type's PRM joins its tiles and anchors.
  for (std::size_t t = 0; t < types.size(); ++t) {
    core::Rng rng(core::derive_seed(in.seed, core::SeedStream::layer_samples, t));
    for (const auto v : graph::add_samples(roadmap, static_cast<int>(t), spaces[t], in.prm.samples, rng, in.stop))
      members[t].push_back(v);
    in.stop.check();
    out.layers.push_back(std::make_unique<graph::LayerIndex>(roadmap, members[t], graph::heading_weight(types[t]),
                                                             &types[t], spaces[t].area()));
    graph::join_k_nearest(roadmap, *out.layers.back(), static_cast<std::size_t>(in.prm.k), types[t], in.stop);
  }
  return out;
}

}  // namespace itplan::templates
