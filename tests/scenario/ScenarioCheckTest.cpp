// A scenario built in C++ without any file is checked by the same rules.
#include <itplan/scenario/ScenarioCheck.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

scenario::Scenario river_in_code() {
  scenario::Scenario s;
  s.name = "code";
  s.world.bounds = {0, 0, 100, 60};
  s.world.default_terrain = "land";
  s.world.terrain.push_back({"water", {{45, 0}, {55, 0}, {55, 60}, {45, 60}}, {}});
  s.agent_types.push_back({"truck", {"land"}, geometry::BoxFootprint{2, 1}, 1.5, 1.0});
  s.agent_types.push_back({"boat", {"water"}, geometry::BoxFootprint{3, 1.2}, 2.0, 1.0});
  s.robots.push_back({"truck1", "truck", {10, 30, 0}});
  s.robots.push_back({"boat1", "boat", {50, 50, 1.5708}});
  s.templates.push_back(
      {"dock", 4.0, {{"truck", {-8, 0, 0}, {-1.8, 0, 0}}, {"boat", {8, 0, 3.14159}, {2, 0, 3.14159}}}});
  s.placements.push_back({"dock", geometry::Pose2{45, 30, 0}, std::nullopt});
  s.tasks.push_back({"package", {5, 30}, {95, 30}, 1.0});
  return s;
}

TEST(ScenarioCheck, ScenarioBuiltInCodeIsValid) {
  const auto check = scenario::check_scenario(river_in_code());
  EXPECT_TRUE(check.ok());
  EXPECT_TRUE(check.problems.empty());
  ASSERT_EQ(check.free_spaces.size(), 2u);
  EXPECT_NEAR(check.free_spaces[1].area(), 600.0, 1e-9);
}

TEST(ScenarioCheck, ProblemsNameTheirKeyPath) {
  auto s = river_in_code();
  s.robots[1].start = {30, 30, 0};            // a boat on land
  s.agent_types.push_back(s.agent_types[0]);  // a duplicate name
  s.planner.prm.k = 0;
  const auto check = scenario::check_scenario(s);
  ASSERT_FALSE(check.ok());
  std::vector<std::string> paths;
  for (const auto& p : check.problems) paths.push_back(p.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"agent_types.truck", "planner.k"}));
  // With the duplicate gone the geometry is checked, and the boat's start fails.
  s.agent_types.pop_back();
  const auto again = scenario::check_scenario(s);
  ASSERT_EQ(again.problems.size(), 2u);
  EXPECT_EQ(again.problems[0].path, "robots[1].start");
  EXPECT_EQ(again.problems[1].path, "planner.k");
}

TEST(ScenarioCheck, SamplesTimesNeighboursIsBounded) {
  auto s = river_in_code();
  s.planner.prm.samples = 1'000'000;
  s.planner.prm.k = 10;  // 10^7 motions a layer at most: accepted
  EXPECT_TRUE(scenario::check_scenario(s).ok());
  s.planner.prm.k = 11;
  const auto check = scenario::check_scenario(s);
  ASSERT_FALSE(check.ok());
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_EQ(check.problems[0].path, "planner.k");
  EXPECT_NE(check.problems[0].message.find("1000000 x 11"), std::string::npos);
}

TEST(ScenarioCheck, NoTasksIsAWarning) {
  auto s = river_in_code();
  s.tasks.clear();
  const auto check = scenario::check_scenario(s);
  EXPECT_TRUE(check.ok());
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_EQ(check.problems[0].severity, scenario::Severity::warning);
}

}  // namespace
}  // namespace itplan::test
