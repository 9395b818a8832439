#include <itplan/templates/TemplateBuilder.hpp>

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Prm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace itplan::templates {
namespace {

using geometry::Point2;
using geometry::Polygon;
using geometry::Pose2;

// A footprint at a pose as a polygon obstacle; circles as a circumscribed 16-gon.
Polygon footprint_polygon(const geometry::Footprint& footprint, const Pose2& pose) {
  if (const auto* c = std::get_if<geometry::CircleFootprint>(&footprint))
    return geometry::regular_polygon(pose.position(), c->radius / std::cos(std::numbers::pi / 16), 16);
  return geometry::world_vertices(footprint, pose);
}

int type_index(const TemplateSpec& spec, std::size_t i, const std::vector<geometry::AgentType>& types) {
  const Participant& p = spec.participants[i];
  const auto it = std::find_if(types.begin(), types.end(), [&](const auto& t) { return t.name == p.type; });
  if (it == types.end())
    throw TemplateError(spec.name, static_cast<int>(i),
                        "template '" + spec.name + "': unknown agent type '" + p.type + "'");
  return static_cast<int>(it - types.begin());
}

// The empty world: a box around every start and goal, with room to manoeuvre.
geometry::Bounds template_box(const TemplateSpec& spec, const std::vector<geometry::AgentType>& types) {
  double margin = 1.0;
  for (std::size_t i = 0; i < spec.participants.size(); ++i)
    margin = std::max(margin, 2.0 * geometry::bounding_radius(types[type_index(spec, i, types)].footprint));
  geometry::Bounds box{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : spec.participants) {
    for (const Pose2& q : {p.start, p.goal}) {
      box = {std::min(box.xmin, q.x - margin), std::min(box.ymin, q.y - margin), std::max(box.xmax, q.x + margin),
             std::max(box.ymax, q.y + margin)};
    }
  }
  return box;
}

// Participant i's free space: the box, with every other participant standing at its goal.
geometry::FreeSpace participant_space(const TemplateSpec& spec, std::size_t i,
                                      const std::vector<geometry::AgentType>& types, const geometry::Bounds& box) {
  geometry::AgentType type = types[type_index(spec, i, types)];
  geometry::World world;
  world.bounds = box;
  world.default_terrain = "template";
  type.terrain = {"template"};
  for (std::size_t j = 0; j < spec.participants.size(); ++j) {
    if (j == i) continue;
    const auto& other = spec.participants[j];
    world.obstacles.push_back({footprint_polygon(types[type_index(spec, j, types)].footprint, other.goal)});
  }
  return geometry::FreeSpace(world, type);
}

// A small PRM from start (vertex 0) and goal (vertex 1), checked eagerly: it
// is built once and reused at every placement.
graph::Roadmap participant_prm(const Participant& me, const geometry::FreeSpace& space, long samples,
                               const graph::PrmSettings& prm, core::Rng& rng, const core::StopCondition& stop) {
  graph::Roadmap roadmap;
  graph::VertexData data;
  data.layer = 0;
  std::vector<graph::VertexId> members;
  for (const Pose2& end : {me.start, me.goal}) {
    data.pose = end;
    members.push_back(roadmap.add_vertex(data));
  }
  for (const auto v : graph::add_samples(roadmap, 0, space, samples, rng, stop)) members.push_back(v);
  const graph::LayerIndex index(roadmap, members, graph::heading_weight(space.agent_type()), &space.agent_type(),
                                space.area());
  graph::join_k_nearest(roadmap, index, static_cast<std::size_t>(prm.k), space.agent_type(), stop);
  // The start to the goal directly, too: an approach is most often one
  // motion, which random samples with random headings rarely give a car.
  if (!roadmap.joined(0, 1)) graph::add_type_motion(roadmap, space.agent_type(), 0, 1);
  graph::check_motions(roadmap, {&space}, prm.resolution, stop);
  return roadmap;
}

// The vertices `from` reaches over valid motions, in breadth-first order
// (which numbers the participant's roadmap), and each one's place in it.
std::pair<std::vector<graph::VertexId>, std::vector<std::uint32_t>> reachable(const graph::Roadmap& roadmap,
                                                                              graph::VertexId from) {
  std::vector<std::uint32_t> place(roadmap.num_vertices(), graph::kNone);
  std::vector<graph::VertexId> order{from};
  place[from] = 0;
  for (std::size_t head = 0; head < order.size(); ++head) {
    for (const auto [w, e, weight] : roadmap.out_edges(order[head])) {
      if (!roadmap.usable(e, /*motion_only=*/true) || place[w] != graph::kNone) continue;
      place[w] = static_cast<std::uint32_t>(order.size());
      order.push_back(w);
    }
  }
  return {std::move(order), std::move(place)};
}

}  // namespace

BuiltTemplate build_template(const TemplateSpec& spec, const std::vector<geometry::AgentType>& types, long samples,
                             const graph::PrmSettings& prm, core::Rng& rng, const core::StopCondition& stop) {
  const geometry::Bounds box = template_box(spec, types);
  BuiltTemplate built{spec.name, spec.handoff_cost, {}};
  for (std::size_t i = 0; i < spec.participants.size(); ++i) {
    const Participant& me = spec.participants[i];
    const int type = type_index(spec, i, types);
    const std::string who =
        "template '" + spec.name + "': participant " + std::to_string(i) + " (" + types[type].name + ")";
    auto fail = [&](const std::string& why) { throw TemplateError(spec.name, static_cast<int>(i), who + ": " + why); };
    const geometry::FreeSpace space = participant_space(spec, i, types, box);
    if (!space.is_valid(me.start))
      fail("its start " + geometry::to_string(me.start) + " is blocked: " + space.explain(me.start));
    if (!space.is_valid(me.goal))
      fail("its goal " + geometry::to_string(me.goal) + " is blocked: " + space.explain(me.goal));

    const graph::Roadmap roadmap = participant_prm(me, space, samples, prm, rng, stop);
    constexpr graph::VertexId kStart = 0, kGoal = 1;
    // Keep the component of the start, which must hold the goal.
    const auto [order, place] = reachable(roadmap, kStart);
    if (place[kGoal] == graph::kNone)
      fail("no path from its start " + geometry::to_string(me.start) + " to its goal " + geometry::to_string(me.goal) +
           " with " + std::to_string(samples) + " samples (raise planner.template_samples, or move the start)");
    ParticipantRoadmap out;
    out.type = type;
    out.start = place[kStart];
    out.goal = place[kGoal];
    for (const auto v : order) out.poses.push_back(roadmap.vertex(v).pose);
    for (const auto v : order)
      for (const auto [w, e, weight] : roadmap.out_edges(v))
        if (roadmap.usable(e, /*motion_only=*/true) && place[v] < place[w]) out.edges.emplace_back(place[v], place[w]);
    std::sort(out.edges.begin(), out.edges.end());
    built.participants.push_back(std::move(out));
  }
  return built;
}

}  // namespace itplan::templates
