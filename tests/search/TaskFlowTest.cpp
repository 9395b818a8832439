// The task-flow search's parts on small hand-built roadmaps: the A* bound's
// payload speed, and the task and interaction edges taken out where no robot
// can come.
#include <itplan/search/StaffedComponents.hpp>
#include <itplan/search/TaskFlow.hpp>

#include <gtest/gtest.h>

#include <optional>

namespace itplan::test {
namespace {

graph::VertexId vertex(graph::Roadmap& r, int layer, double x, double y) {
  graph::VertexData d;
  d.layer = layer;
  d.pose = {x, y, 0};
  return r.add_vertex(d);
}

graph::Edge edge(graph::Roadmap& r, graph::VertexId a, graph::VertexId b, graph::EdgeKind kind, double weight) {
  graph::EdgeData d;
  d.kind = kind;
  d.weight = weight;
  return r.add_edge(a, b, d);
}

std::vector<geometry::AgentType> two_types() {
  return {{"truck", {"land"}, geometry::BoxFootprint{2, 1}, 1.5, 1.0},
          {"boat", {"water"}, geometry::CircleFootprint{0.8}, 3.0, 1.0}};
}

TEST(TaskFlow, ThePayloadIsNoFasterThanTheFastestTypeOrTheLongestHandoffJump) {
  graph::Roadmap r;
  const auto a = vertex(r, 0, 0, 0), b = vertex(r, 1, 4, 0);
  edge(r, a, b, graph::EdgeKind::interaction, 2.0);  // 4 m in 2 s: 2 m/s, slower than the boat
  EXPECT_EQ(search::payload_speed_bound(r, two_types()), std::optional<double>(3.0));
  const auto c = vertex(r, 1, 24, 0);
  edge(r, a, c, graph::EdgeKind::interaction, 4.0);  // 24 m in 4 s: 6 m/s
  EXPECT_EQ(search::payload_speed_bound(r, two_types()), std::optional<double>(6.0));
  edge(r, b, c, graph::EdgeKind::interaction, 0.0);  // a free jump of 20 m: no bound holds
  EXPECT_EQ(search::payload_speed_bound(r, two_types()), std::nullopt);
}

TEST(TaskFlow, EdgesIntoComponentsWithoutARobotAreTakenOut) {
  graph::Roadmap r;
  // Layer 0: two components, {a, b} with the robot and {c} without; a task node t.
  const auto a = vertex(r, 0, 0, 0), b = vertex(r, 0, 1, 0), c = vertex(r, 0, 9, 0);
  r.add_motion(a, b, 1.0);
  graph::VertexData task;
  task.role = graph::VertexRole::task_start;
  const auto t = r.add_vertex(task);
  const graph::Edge to_b = edge(r, t, b, graph::EdgeKind::task, 0.0);
  const graph::Edge to_c = edge(r, t, c, graph::EdgeKind::task, 0.0);
  const graph::Edge from_c = edge(r, c, a, graph::EdgeKind::interaction, 3.0);
  search::forbid_unstaffed_components(r, {a});
  EXPECT_TRUE(r.usable(to_b));
  EXPECT_FALSE(r.usable(to_c));
  EXPECT_FALSE(r.usable(from_c));
  EXPECT_TRUE(r.usable(r.motion_edge(0)));  // motions stay: robots drive there
}

}  // namespace
}  // namespace itplan::test
