// What the loader reads, key by key, and the input forms it accepts.
#include "support/Paths.hpp"
#include "support/ScenarioText.hpp"

#include <itplan/io/ScenarioWriter.hpp>

#include <filesystem>

namespace itplan::test {
namespace {

using geometry::BoxFootprint;
using geometry::CircleFootprint;

TEST(Loader, ReadsEveryKeyOfTheBaseScenario) {
  const auto loaded = io::load_scenario_text(kBaseScenario, "base.yaml");
  const scenario::Scenario& s = loaded.scenario;
  EXPECT_EQ(s.world.bounds.xmax, 100.0);
  EXPECT_EQ(s.world.bounds.ymax, 60.0);
  EXPECT_EQ(s.world.default_terrain, "land");
  ASSERT_EQ(s.world.terrain.size(), 1u);
  EXPECT_EQ(s.world.terrain[0].kind, "water");
  EXPECT_EQ(s.world.terrain[0].polygon.size(), 4u);
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(s.world.obstacles[0].polygon[2], geometry::Point2(25, 30));
  ASSERT_EQ(s.agent_types.size(), 2u);
  EXPECT_EQ(s.agent_types[0].name, "truck");
  EXPECT_EQ(std::get<BoxFootprint>(s.agent_types[0].footprint).length, 2.0);
  EXPECT_EQ(s.agent_types[0].speed, 1.5);
  EXPECT_EQ(s.agent_types[0].angular_speed, 1.0);  // the default
  EXPECT_EQ(std::get<CircleFootprint>(s.agent_types[1].footprint).radius, 0.6);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[1].name, "boat1");
  EXPECT_EQ(s.robots[1].type, "boat");
  EXPECT_EQ(s.robots[1].start.theta, 1.5708);
  ASSERT_EQ(s.templates.size(), 1u);
  EXPECT_EQ(s.templates[0].handoff_cost, 4.0);
  ASSERT_EQ(s.templates[0].participants.size(), 2u);
  EXPECT_EQ(s.templates[0].participants[1].goal.x, 2.0);
  ASSERT_EQ(s.placements.size(), 1u);
  ASSERT_TRUE(s.placements[0].pose.has_value());
  EXPECT_EQ(s.placements[0].pose->x, 45.0);
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_EQ(s.tasks[0].goal, geometry::Point2(95, 30));
  EXPECT_EQ(s.planner.prm.samples, 400);
  EXPECT_EQ(s.planner.prm.k, 10);  // the default
  EXPECT_FALSE(s.seed.has_value());
  ASSERT_EQ(loaded.free_spaces.size(), 2u);
  EXPECT_NEAR(loaded.free_spaces[0].area(), 6000.0 - 600.0 - 50.0, 1e-9);
  EXPECT_NEAR(loaded.free_spaces[1].area(), 600.0, 1e-9);
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(Loader, ReadsOptionalKeys) {
  std::string text = insert_line(2, "name: custom\nseed: 18446744073709551615");  // two lines more
  text = insert_line(10, "      holes: [[[47, 10], [53, 10], [53, 20], [47, 20]]]", text);
  text = with_line(20, "    footprint: {polygon: [[-1, -0.5], [1, -0.5], [1.2, 0], [1, 0.5], [-1, 0.5]]}", text);
  text = insert_line(22, "    angular_speed: 0.5", text);
  text = with_line(33, "  - {template: dock, auto: {count: 2, between: [land, water]}}", text);
  text +=
      "  k: 7\n  template_samples: 30\n  resolution: 0.05\n  search: dijkstra\n  detours: false\n  insertion: order\n";
  const auto loaded = io::load_scenario_text(text, "optional.yaml");
  const scenario::Scenario& s = loaded.scenario;
  EXPECT_EQ(s.name, "custom");
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  ASSERT_EQ(s.world.terrain[0].holes.size(), 1u);
  EXPECT_EQ(std::get<geometry::PolygonFootprint>(s.agent_types[1].footprint).points.size(), 5u);
  EXPECT_EQ(s.agent_types[1].angular_speed, 0.5);
  ASSERT_TRUE(s.placements[0].automatic.has_value());
  EXPECT_FALSE(s.placements[0].pose.has_value());
  EXPECT_EQ(s.placements[0].automatic->count, 2);
  EXPECT_EQ(s.placements[0].automatic->between[1], "water");
  EXPECT_EQ(s.planner.prm.k, 7);
  EXPECT_EQ(s.planner.templates.template_samples, 30);
  EXPECT_EQ(s.planner.prm.resolution, 0.05);
  EXPECT_EQ(s.planner.search, graph::SearchAlgorithm::dijkstra);
  EXPECT_FALSE(s.planner.detours);
  EXPECT_TRUE(io::load_scenario_text(io::scenario_yaml(s), "again.yaml").scenario.planner.detours == false);
  EXPECT_EQ(s.planner.insertion, scenario::Insertion::order);
  EXPECT_EQ(s.tasks[0].release, 0.0);  // the default
  // A release time, read and written back.
  std::string released = text;
  released.replace(released.find("radius: 1.0}"), 12, "radius: 1.0, release: 12.5}");
  const scenario::Scenario later = io::load_scenario_text(released, "release.yaml").scenario;
  EXPECT_EQ(later.tasks[0].release, 12.5);
  EXPECT_EQ(io::load_scenario_text(io::scenario_yaml(later), "again.yaml").scenario.tasks[0].release, 12.5);
  EXPECT_EQ(io::load_scenario_text(io::scenario_yaml(s), "again.yaml").scenario.planner.insertion,
            scenario::Insertion::order);
  // The island in the river is land again for trucks only where it is a hole.
  EXPECT_NEAR(loaded.free_spaces[1].area(), 600.0 - 60.0, 1e-9);
}

TEST(Loader, UnknownKeyIsAWarningNamingTheClosestKey) {
  const std::string text = with_line(31, "  - {name: package, start: [5, 30], goal: [95, 30], raduis: 1.0}");
  const auto loaded = io::load_scenario_text(text, "w.yaml");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0].str(),
            "w.yaml:31:53: warning: tasks[0].raduis: unknown key 'raduis'; did you mean 'radius'?");
}

TEST(Loader, UnknownKeyIsAnErrorWhenStrict) {
  const std::string text = with_line(31, "  - {name: package, start: [5, 30], goal: [95, 30], raduis: 1.0}");
  const auto errors = errors_of(text, {.strict = true});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].severity, scenario::Severity::error);
  EXPECT_EQ(errors[0].line, 31);
  EXPECT_EQ(errors[0].column, 53);
}

TEST(Loader, AcceptsByteOrderMarkAndCrlf) {
  std::string crlf;
  for (const char c : std::string(kBaseScenario)) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const auto loaded = io::load_scenario_text("\xEF\xBB\xBF" + crlf, "crlf.yaml");
  EXPECT_EQ(loaded.scenario.robots.size(), 2u);
  EXPECT_EQ(loaded.scenario.agent_types[0].name, "truck");  // no stray '\r'
  // Positions still count lines as the user sees them.
  const auto errors = errors_of("\xEF\xBB\xBF" + with_line(14, "    speed: 0\r"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 14);
  EXPECT_EQ(errors[0].column, 12);
}

TEST(Loader, ExamplesLoad) {
  for (const char* name : {"river", "field", "lake"}) {
    const auto path = std::filesystem::path(test::source_dir()) / "examples" / (std::string(name) + ".yaml");
    const auto loaded = io::load_scenario_file(path, {.strict = true});
    EXPECT_EQ(loaded.scenario.name, name);
    EXPECT_FALSE(loaded.scenario.tasks.empty());
    for (const auto& f : loaded.free_spaces) EXPECT_GT(f.area(), 0.0) << name << " " << f.agent_type().name;
  }
}

TEST(Loader, MissingFile) {
  try {
    io::load_scenario_file("/nonexistent/scenario.yaml");
    FAIL() << "expected an InputError";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).str(), "/nonexistent/scenario.yaml:1:1: error: cannot read the file: no such file");
  }
  try {
    io::load_scenario_file(std::filesystem::temp_directory_path());
    FAIL() << "expected an InputError";
  } catch (const io::InputError& e) {
    EXPECT_NE(e.diagnostics().at(0).str().find("cannot read the file: it is a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace itplan::test
