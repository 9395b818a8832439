#include <itplan/templates/TemplateBuilder.hpp>

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Prm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

namespace itplan::templates {
namespace {

using geometry::Point2;
using geometry::Polygon;
using geometry::Pose2;

// A footprint at a pose as a polygon obstacle; circles as a circumscribed 16-gon.
Polygon footprint_polygon(const geometry::Footprint& footprint, const Pose2& pose) {
  if (const auto* c = std::get_if<geometry::CircleFootprint>(&footprint)) {
    Polygon out;
    const double r = c->radius / std::cos(std::numbers::pi / 16);
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * std::numbers::pi * k / 16;
      out.push_back(pose.position() + r * Point2(std::cos(a), std::sin(a)));
    }
    return out;
  }
  return geometry::world_vertices(footprint, pose);
}

}  // namespace

BuiltTemplate build_template(const TemplateSpec& spec, const std::vector<geometry::AgentType>& types,
                             long samples, const graph::PrmSettings& prm, geometry::Rng& rng) {
  auto type_of = [&](const Participant& p) {
    const auto it = std::find_if(types.begin(), types.end(), [&](const auto& t) { return t.name == p.type; });
    if (it == types.end()) {
      const auto i = static_cast<int>(&p - spec.participants.data());
      throw TemplateError(spec.name, i, "template '" + spec.name + "': unknown agent type '" + p.type + "'");
    }
    return static_cast<int>(it - types.begin());
  };

  // The empty world: a box around every start and goal, with room to manoeuvre.
  double margin = 1.0;
  for (const auto& p : spec.participants) margin = std::max(margin, 2.0 * geometry::bounding_radius(types[type_of(p)].footprint));
  geometry::Bounds box{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : spec.participants) {
    for (const Pose2& q : {p.start, p.goal}) {
      box = {std::min(box.xmin, q.x - margin), std::min(box.ymin, q.y - margin), std::max(box.xmax, q.x + margin),
             std::max(box.ymax, q.y + margin)};
    }
  }

  BuiltTemplate built{spec.name, spec.handoff_cost, {}};
  for (std::size_t i = 0; i < spec.participants.size(); ++i) {
    const Participant& me = spec.participants[i];
    geometry::AgentType type = types[type_of(me)];
    const std::string who = "template '" + spec.name + "': participant " + std::to_string(i) + " (" + type.name + ")";
    geometry::World world;
    world.bounds = box;
    world.default_terrain = "template";
    type.terrain = {"template"};
    for (std::size_t j = 0; j < spec.participants.size(); ++j) {
      if (j == i) continue;
      const auto& other = spec.participants[j];
      world.obstacles.push_back({footprint_polygon(types[type_of(other)].footprint, other.goal)});
    }
    const geometry::FreeSpace space(world, type);
    if (!space.is_valid(me.start))
      throw TemplateError(spec.name, static_cast<int>(i), who + ": its start " + geometry::to_string(me.start) + " is blocked: " + space.explain(me.start));
    if (!space.is_valid(me.goal))
      throw TemplateError(spec.name, static_cast<int>(i), who + ": its goal " + geometry::to_string(me.goal) + " is blocked: " + space.explain(me.goal));

    // A small PRM, checked eagerly: it is built once and reused at every placement.
    graph::Roadmap roadmap;
    graph::VertexData data;
    data.layer = 0;
    data.pose = me.start;
    const graph::VertexId start = roadmap.add_vertex(data);
    data.pose = me.goal;
    const graph::VertexId goal = roadmap.add_vertex(data);
    std::vector<graph::VertexId> members{start, goal};
    for (const auto v : graph::add_samples(roadmap, 0, space, samples, rng)) members.push_back(v);
    const graph::LayerIndex index(roadmap, members, graph::heading_weight(type));
    graph::join_k_nearest(roadmap, index, static_cast<std::size_t>(prm.k), type);
    std::vector<std::vector<graph::VertexId>> adjacent(roadmap.num_vertices());
    std::vector<char> decided(roadmap.num_motions(), 0);
    for (const graph::Edge e : roadmap.edges()) {
      const auto& d = roadmap.edge(e);
      if (decided[d.motion]) continue;
      decided[d.motion] = 1;
      const auto a = roadmap.source(e), b = roadmap.target(e);
      if (!space.is_motion_valid(roadmap.vertex(a).pose, roadmap.vertex(b).pose, prm.resolution)) continue;
      adjacent[a].push_back(b);
      adjacent[b].push_back(a);
    }
    // Keep the component of the start, which must hold the goal.
    std::vector<std::uint32_t> keep(roadmap.num_vertices(), graph::kNone);
    std::vector<graph::VertexId> order{start};
    keep[start] = 0;
    for (std::size_t head = 0; head < order.size(); ++head) {
      for (const auto w : adjacent[order[head]]) {
        if (keep[w] != graph::kNone) continue;
        keep[w] = static_cast<std::uint32_t>(order.size());
        order.push_back(w);
      }
    }
    if (keep[goal] == graph::kNone) {
      throw TemplateError(spec.name, static_cast<int>(i), who + ": no path from its start " + geometry::to_string(me.start) + " to its goal " +
                          geometry::to_string(me.goal) + " with " + std::to_string(samples) +
                          " samples (raise planner.template_samples, or move the start)");
    }
    ParticipantRoadmap out;
    out.type = type_of(me);
    out.start = keep[start];
    out.goal = keep[goal];
    for (const auto v : order) out.poses.push_back(roadmap.vertex(v).pose);
    for (const auto v : order)
      for (const auto w : adjacent[v])
        if (keep[v] < keep[w]) out.edges.emplace_back(keep[v], keep[w]);
    std::sort(out.edges.begin(), out.edges.end());
    built.participants.push_back(std::move(out));
  }
  return built;
}

}  // namespace itplan::templates
