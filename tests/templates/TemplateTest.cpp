// Alg. 1 (template building) and tiling, on their own.
#include "support/Worlds.hpp"

#include <itplan/templates/CombinedRoadmap.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace itplan::test {
namespace {

templates::TemplateSpec dock() {
  return {"dock", 4.0, {{"truck", {-8, 0, 0}, {-1.8, 0, 0}}, {"boat", {8, 0, 3.14159}, {2.0, 0, 3.14159}}}};
}

TEST(TemplateBuilder, EachParticipantReachesItsGoalAroundTheOthers) {
  const std::vector<geometry::AgentType> types{truck(), boat()};
  core::Rng rng(3);
  const auto built = templates::build_template(dock(), types, 60, {}, rng);
  ASSERT_EQ(built.participants.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& part = built.participants[i];
    EXPECT_EQ(part.type, static_cast<int>(i));
    EXPECT_EQ(part.poses[part.start], dock().participants[i].start);
    EXPECT_EQ(part.poses[part.goal], dock().participants[i].goal);
    EXPECT_FALSE(part.edges.empty());
  }
  // Every edge is clear of the other participant standing at its goal.
  geometry::World w;
  w.bounds = {-30, -30, 30, 30};
  w.default_terrain = "any";
  w.obstacles.push_back({geometry::world_vertices(boat().footprint, dock().participants[1].goal)});
  auto t = truck();
  t.terrain = {"any"};
  const geometry::FreeSpace space(w, t);
  const auto& part = built.participants[0];
  for (const auto& [a, b] : part.edges) EXPECT_TRUE(space.is_motion_valid(part.poses[a], part.poses[b], 0.1));
}

TEST(TemplateBuilder, BlockedGoalIsAnError) {
  auto spec = dock();
  spec.participants[1].goal = {-1.5, 0, 0};  // on top of the truck's goal
  core::Rng rng(1);
  EXPECT_THROW(templates::build_template(spec, {truck(), boat()}, 60, {}, rng), templates::TemplateError);
}

TEST(Tiling, CopiesAreRotatedByThePlacement) {
  // A diagonal shore: a placement at an angle that is not a multiple of a right angle.
  const double a = 0.7;
  geometry::World w;
  w.bounds = {0, 0, 100, 100};
  w.default_terrain = "land";
  // Water on the far side of the line through (50, 50) with direction (-sin a, cos a).
  const geometry::Point2 n(std::cos(a), std::sin(a)), d(-std::sin(a), std::cos(a)), c(50, 50);
  w.terrain.push_back({"water", {c - 80 * d, c + 80 * d, c + 80 * d + 80 * n, c - 80 * d + 80 * n}, {}});
  for (auto& p : w.terrain[0].polygon) p = p.cwiseMax(0.0).cwiseMin(100.0);
  const std::vector<geometry::AgentType> types{truck(), boat()};
  const std::vector<geometry::FreeSpace> spaces = [&] {
    std::vector<geometry::FreeSpace> s;
    for (const auto& t : types) s.emplace_back(w, t);
    return s;
  }();
  core::Rng rng(2);
  const std::vector<templates::BuiltTemplate> built{templates::build_template(dock(), types, 60, {}, rng)};
  templates::CombinedRoadmapInput in;
  in.types = &types;
  in.spaces = &spaces;
  in.templates = &built;
  in.placements = {{0, {50, 50, a}}};
  in.prm.samples = 50;
  const auto combined = templates::build_combined_roadmap(in);
  EXPECT_TRUE(combined.warnings.empty());
  int interactions = 0;
  for (graph::VertexId v = 0; v < combined.roadmap.num_vertices(); ++v) {
    const auto& data = combined.roadmap.vertex(v);
    if (data.role != graph::VertexRole::interaction) continue;
    const geometry::Pose2 goal = dock().participants[data.participant].goal;
    // By hand: rotate by a, then translate.
    EXPECT_NEAR(data.pose.x, 50 + std::cos(a) * goal.x - std::sin(a) * goal.y, 1e-12);
    EXPECT_NEAR(data.pose.y, 50 + std::sin(a) * goal.x + std::cos(a) * goal.y, 1e-12);
    EXPECT_NEAR(geometry::angle_difference(data.pose.theta, a + goal.theta), 0.0, 1e-12);
    EXPECT_TRUE(spaces[data.layer].is_valid(data.pose));
    ++interactions;
  }
  EXPECT_EQ(interactions, 2);
  int interaction_edges = 0;
  for (const graph::Edge e : combined.roadmap.edges()) {
    const auto& edge = combined.roadmap.edge(e);
    if (edge.kind != graph::EdgeKind::interaction) continue;
    ++interaction_edges;
    EXPECT_EQ(edge.weight, 4.0);
    EXPECT_EQ(edge.placement, 0);
  }
  EXPECT_EQ(interaction_edges, 2);  // truck to boat and boat to truck
}

}  // namespace
}  // namespace itplan::test
