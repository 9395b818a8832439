// Automatic placement: shorelines and their normals on straight, rotated and
// curved boundaries, candidates that fit, the placements chosen for the river
// where geometry says they must be, the same result for the same seed, and
// the message when nothing fits.
#include "support/PlacementWorlds.hpp"
#include "support/Planning.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/placement/Shoreline.hpp>
#include <itplan/placement/Stations.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

using core::kPi;
using geometry::Point2;

geometry::World river_world() {
  geometry::World w;
  w.bounds = {0, 0, 100, 60};
  w.terrain.push_back({"water", {{45, 0}, {55, 0}, {55, 60}, {45, 60}}, {}});
  return w;
}

TEST(Shorelines, TheRiverHasTwoBanksWhoseNormalsPointIntoTheWater) {
  const auto lines = placement::extract_shorelines(river_world(), "land", "water");
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& line : lines) {
    EXPECT_NEAR(line.length(), 60.0, 1e-9);
    EXPECT_FALSE(line.closed());
    for (const double s : {0.0, 17.5, 60.0}) {
      const auto p = line.at(s);
      const bool west = p.point.x() < 50;
      EXPECT_NEAR(p.point.x(), west ? 45.0 : 55.0, 1e-9);
      EXPECT_NEAR(p.normal.x(), west ? 1.0 : -1.0, 1e-12);  // from land into water
      EXPECT_NEAR(geometry::angle_difference(p.frame().theta, west ? 0.0 : kPi), 0.0, 1e-12);
    }
  }
  // The other way round, the normals turn round too.
  const auto back = placement::extract_shorelines(river_world(), "water", "land");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].at(10).normal.x(), back[0].at(10).point.x() < 50 ? -1.0 : 1.0, 1e-12);
}

TEST(Shorelines, AnObstacleOnTheBankCutsItAndTheBoundsEndIt) {
  geometry::World w = river_world();
  w.obstacles.push_back({{{40, 20}, {50, 20}, {50, 25}, {40, 25}}});  // across the west bank
  const auto lines = placement::extract_shorelines(w, "land", "water");
  ASSERT_EQ(lines.size(), 3u);
  double total = 0;
  for (const auto& l : lines) total += l.length();
  EXPECT_NEAR(total, 115.0, 1e-9);
  EXPECT_NEAR(lines[0].length(), 60.0, 1e-9);  // the east bank, whole
}

TEST(Shorelines, ARotatedRiverHasRotatedNormals) {
  const double a = 0.5;                                           // radians
  const Point2 centre(50, 30), along(-std::sin(a), std::cos(a));  // the river's centre line
  auto turn = [&](Point2 p) {
    const Point2 d = p - centre;
    return Point2(centre.x() + std::cos(a) * d.x() - std::sin(a) * d.y(),
                  centre.y() + std::sin(a) * d.x() + std::cos(a) * d.y());
  };
  geometry::World w;
  w.bounds = {-50, -50, 150, 110};
  // Long enough that the bounds cut it: two banks, no ends.
  w.terrain.push_back({"water", {turn({45, -100}), turn({55, -100}), turn({55, 160}), turn({45, 160})}, {}});
  const auto lines = placement::extract_shorelines(w, "land", "water");
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& line : lines) {
    for (double s = 0; s <= line.length(); s += line.length() / 7) {
      const auto p = line.at(s);
      const Point2 d = p.point - centre;
      const Point2 across = d - d.dot(along) * along;  // from the centre line to the bank
      EXPECT_NEAR(across.norm(), 5.0, 1e-9);
      EXPECT_NEAR(p.normal.dot(-across / across.norm()), 1.0, 1e-12);  // into the water
      const double expected = std::atan2(-across.y(), -across.x());
      EXPECT_NEAR(geometry::angle_difference(p.frame().theta, expected), 0.0, 1e-12);
    }
  }
}

TEST(Shorelines, ARoundLakeIsOneClosedLineWithNormalsTowardsItsCentre) {
  geometry::World w;
  w.bounds = {0, 0, 100, 100};
  geometry::Polygon lake;
  for (int i = 0; i < 36; ++i) lake.emplace_back(50 + 30 * std::cos(i * kPi / 18), 50 + 30 * std::sin(i * kPi / 18));
  w.terrain.push_back({"water", lake, {}});
  const auto lines = placement::extract_shorelines(w, "land", "water");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed());
  EXPECT_NEAR(lines[0].length(), 36 * 2 * 30 * std::sin(kPi / 36), 1e-9);
  for (double s = 0; s < lines[0].length(); s += 7.3) {
    const auto p = lines[0].at(s);
    EXPECT_GT(p.normal.dot((Point2(50, 50) - p.point).normalized()), 0.99);
  }
}

TEST(Stations, TemplatesFitAlongTheBanksButNotWhereTheBoundsCutThem) {
  const io::LoadedScenario loaded = io::load_scenario_text(example("river-auto"), "river-auto.yaml");
  const auto& s = loaded.scenario;
  core::Rng rng(1);
  const auto built = templates::build_template(s.templates[0], s.agent_types, s.planner.templates.template_samples,
                                               s.planner.prm, rng);
  const placement::TemplateWays ways = placement::template_ways(built);
  const placement::ShoreCoordinate shore(placement::extract_shorelines(s.world, "land", "water"));
  const auto stations = placement::stations_along(shore, 1.0, ways, loaded.free_spaces, s.planner.prm.resolution);
  ASSERT_EQ(stations.size(), 122u);  // 61 a bank
  long valid = 0;
  for (const auto& st : stations) {
    valid += st.valid;
    // Every participant's interaction pose is valid where the station is.
    if (!st.valid) continue;
    for (std::size_t p = 0; p < ways.ways.size(); ++p)
      EXPECT_TRUE(loaded.free_spaces[ways.types[p]].is_valid(geometry::compose(st.frame, ways.ways[p].back())));
  }
  EXPECT_GT(valid, 100);
  // At the very ends of a bank the boat (3 m long) would stick out of the world.
  EXPECT_FALSE(stations.front().valid);
  EXPECT_FALSE(stations.back().valid);
}

TEST(AutoPlacement, TheRiversDocksFaceEachOtherOnTheStraightLine) {
  const io::LoadedScenario loaded = io::load_scenario_text(example("river-auto"), "river-auto.yaml");
  const auto report = placement::place_templates(loaded.scenario, loaded.free_spaces, 7);
  ASSERT_EQ(report.placements.size(), 2u);
  std::vector<geometry::Pose2> poses{*report.placements[0].pose, *report.placements[1].pose};
  std::sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  // The payload goes from (5, 30) to (95, 30): the shortest crossing is straight across.
  EXPECT_NEAR(poses[0].x, 45.0, 1e-9);
  EXPECT_NEAR(poses[1].x, 55.0, 1e-9);
  // Near the line and facing across; polishing may turn a dock by its first
  // step (20 degrees) or move it a station along where the smoothed plan is quicker.
  EXPECT_NEAR(poses[0].y, 30.0, 5.0);
  EXPECT_NEAR(poses[1].y, 30.0, 5.0);
  EXPECT_LE(std::abs(poses[0].theta), 0.35 + 1e-9);
  EXPECT_GE(std::abs(poses[1].theta), kPi - 0.35 - 1e-9);
  EXPECT_FALSE(report.fallback);
  // The best few estimates were planned for real and the best plan kept.
  EXPECT_GT(report.confirmed, 1);
  EXPECT_GT(report.planned, 0.0);

  // Planned for real, as good as the hand placement of examples/river.yaml (within 2%).
  const scenario::Scenario placed = placement::with_placements(loaded.scenario, report);
  const Planned automatic = plan_scenario(io::scenario_yaml(placed));
  const Planned by_hand = plan_scenario(example("river"));
  ASSERT_EQ(automatic.result.status, planner::Status::solved);
  EXPECT_TRUE(automatic.check.ok()) << automatic.check.str();
  EXPECT_LE(automatic.result.tasks[0].cost, 1.02 * by_hand.result.tasks[0].cost);
  // The report's cost is the mean over the judging seeds, the run's own among them.
  EXPECT_NEAR(automatic.result.tasks[0].cost, report.planned, 0.03 * report.planned);
}

// bench::tips_lake, the benchmark's star-shaped lake: its four tips are too
// narrow for the boat at the very point, and the shore normals near a tip
// point across it, so a dock there had to stand on an edge, facing sideways,
// 3 to 5% dearer than one in the tip facing along the lake (as by hand).
TEST(AutoPlacement, InALakesNarrowTipsTheDocksSlideInAndFaceAlongTheLake) {
  const io::LoadedScenario automatic = io::load_scenario_text(bench::tips_lake(2, false), "tips.yaml");
  const std::string hand = bench::tips_lake(2, true);
  for (const std::uint64_t seed : {1, 2, 3}) {
    const auto report = placement::place_templates(automatic.scenario, automatic.free_spaces, seed);
    ASSERT_EQ(report.placements.size(), 2u);
    std::vector<geometry::Pose2> poses{*report.placements[0].pose, *report.placements[1].pose};
    std::sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
    // In the tips, slid off the very point into the water, facing along the lake.
    EXPECT_NEAR(poses[0].x, 15.75, 0.6) << "seed " << seed;
    EXPECT_NEAR(poses[0].y, 40.0, 0.6) << "seed " << seed;
    EXPECT_NEAR(geometry::wrap_angle(poses[0].theta), 0.0, 0.1) << "seed " << seed;
    EXPECT_NEAR(poses[1].x, 104.25, 0.6) << "seed " << seed;
    EXPECT_NEAR(std::abs(geometry::wrap_angle(poses[1].theta)), kPi, 0.1) << "seed " << seed;
    // As cheap as the hand placement with the same seed, within 2%.
    const scenario::Scenario placed = placement::with_placements(automatic.scenario, report);
    const io::LoadedScenario by_hand = io::load_scenario_text(hand, "tips-hand.yaml");
    planner::Planner a(placed, automatic.free_spaces, seed), b(by_hand.scenario, by_hand.free_spaces, seed);
    ASSERT_EQ(a.build(), planner::Status::solved);
    ASSERT_EQ(b.build(), planner::Status::solved);
    const double auto_cost = a.plan().tasks[0].cost, hand_cost = b.plan().tasks[0].cost;
    EXPECT_LE(auto_cost, 1.02 * hand_cost) << "seed " << seed;
  }
}

TEST(AutoPlacement, PolishTurnsAndMovesOnlyWhereThePlanGetsCheaper) {
  const io::LoadedScenario loaded = io::load_scenario_text(example("river-auto"), "river-auto.yaml");
  placement::PlacementOptions rough;
  rough.polish = false;
  const auto unpolished = placement::place_templates(loaded.scenario, loaded.free_spaces, 2, rough);
  const auto polished = placement::place_templates(loaded.scenario, loaded.free_spaces, 2);
  EXPECT_EQ(unpolished.polished, 0);
  // Polish starts from the same winner and keeps a move only if it plans cheaper over the judging seeds.
  EXPECT_LE(polished.planned, unpolished.planned);
  if (polished.polished == 0) {
    for (std::size_t i = 0; i < polished.placements.size(); ++i)
      EXPECT_EQ(*polished.placements[i].pose, *unpolished.placements[i].pose);
  }
  EXPECT_GT(polished.confirmed, unpolished.confirmed);
}

TEST(AutoPlacement, AtTheLakesTipsTheDocksFaceAlongTheLakeAsByHand) {
  // The lake's left and right ends are corners of its polygon; there the
  // normal is the corners' bisector, and that is where the hand placements
  // of examples/lake.yaml stand. Automatic placement plans as cheaply.
  std::string text = example("lake");
  const auto from = text.find("placements:");
  text.replace(from, text.find("\n\n", from) - from,
               "placements:\n  - {template: dock, auto: {count: 2, between: [land, water]}}");
  const io::LoadedScenario loaded = io::load_scenario_text(text, "lake-auto.yaml");
  const auto report = placement::place_templates(loaded.scenario, loaded.free_spaces, 7);
  const Planned by_hand = plan_scenario(example("lake"));
  EXPECT_LE(report.planned, 1.02 * by_hand.result.tasks[0].cost);
  const auto tips = placement::extract_shorelines(loaded.scenario.world, "land", "water");
  ASSERT_EQ(tips.size(), 1u);
  const auto corner = tips[0].corners();
  bool faces_along = false;
  for (const double c : corner) {
    const auto p = tips[0].at(c);
    if (p.point.isApprox(geometry::Point2(30, 40))) faces_along = std::abs(p.frame().theta) < 1e-12;
  }
  EXPECT_TRUE(faces_along);  // the bisector at the left tip points straight along the lake
}

TEST(AutoPlacement, SameSeedSamePlacements) {
  const io::LoadedScenario loaded = io::load_scenario_text(example("river-auto"), "river-auto.yaml");
  const auto a = placement::place_templates(loaded.scenario, loaded.free_spaces, 3);
  const auto b = placement::place_templates(loaded.scenario, loaded.free_spaces, 3);
  ASSERT_EQ(a.placements.size(), b.placements.size());
  for (std::size_t i = 0; i < a.placements.size(); ++i) EXPECT_EQ(*a.placements[i].pose, *b.placements[i].pose);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.objective, b.objective);
}

TEST(AutoPlacement, NothingFitsAcrossANarrowCreekAndTheMessageSaysWhere) {
  // The boat's interaction pose 9 m into the water of a river 6 m wide.
  std::string text = replaced(example("river-auto"), "[[45, 0], [55, 0], [55, 60], [45, 60]]",
                              "[[45, 0], [51, 0], [51, 60], [45, 60]]");
  text = replaced(text, "goal: [2.0, 0, 3.14159]", "goal: [9.0, 0, 3.14159]");
  text = replaced(text, "start: [8, 0, 3.14159]", "start: [12, 0, 3.14159]");
  const io::LoadedScenario loaded = io::load_scenario_text(text, "creek.yaml");
  try {
    placement::place_templates(loaded.scenario, loaded.free_spaces, 7);
    FAIL() << "placed a template that cannot fit";
  } catch (const placement::PlacementError& e) {
    EXPECT_EQ(e.placement(), 0);
    EXPECT_NE(std::string(e.what()).find("fits nowhere along the boundary from land into water"), std::string::npos)
        << e.what();
  }
}

TEST(ScenarioWriter, WritesWhatLoadsBackToTheSameScenario) {
  for (const char* name :
       {"river", "lake", "tutorial", "harbour", "river-auto", "east-river", "river-turning", "ferry-channel"}) {
    const io::LoadedScenario first = io::load_scenario_text(example(name), std::string(name) + ".yaml");
    const std::string text = io::scenario_yaml(first.scenario);
    const io::LoadedScenario again = io::load_scenario_text(text, "written.yaml");
    EXPECT_EQ(io::scenario_yaml(again.scenario), text) << name;
    EXPECT_TRUE(again.warnings.empty()) << name;
  }
  // The same plan from the written file as from the original.
  const Planned original = plan_scenario(example("lake"), 5);
  const Planned written =
      plan_scenario(io::scenario_yaml(io::load_scenario_text(example("lake"), "lake.yaml").scenario), 5);
  EXPECT_EQ(original.json["tasks"], written.json["tasks"]);
}

TEST(AutoPlacement, TheEastRiverFromAMapGetsItsPiersAndAPlanTheCheckerAccepts) {
  const io::LoadedScenario loaded = io::load_scenario_text(example("east-river"), "east-river.yaml");
  ASSERT_TRUE(loaded.scenario.world.georef);
  EXPECT_EQ(loaded.scenario.world.georef->crs, "EPSG:32618");
  const auto report = placement::place_templates(loaded.scenario, loaded.free_spaces, 1);
  ASSERT_EQ(report.placements.size(), 3u);
  const std::string placed = io::scenario_yaml(placement::with_placements(loaded.scenario, report));
  EXPECT_NE(placed.find("georef: {crs: \"EPSG:32618\""), std::string::npos);
  const Planned p = plan_scenario(placed, 1);
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  // Produce and parcels cross the river by ferry; tools stay on the land between Brooklyn and Queens.
  EXPECT_EQ(p.result.tasks[0].subtasks.size(), 3u);
  EXPECT_EQ(p.result.tasks[1].subtasks.size(), 3u);
  EXPECT_EQ(p.result.tasks[2].subtasks.size(), 1u);
}

TEST(AutoPlacement, AStopConditionThatRunsOutIsTheReportsStatus) {
  const auto loaded = io::load_scenario_text(example("river-auto"), "river-auto.yaml");
  const placement::PlacementReport late =
      placement::place_templates(loaded.scenario, loaded.free_spaces, 7, {}, core::StopCondition::after(0.0));
  EXPECT_EQ(late.status, planner::Status::timeout);
  EXPECT_TRUE(late.placements.empty());
  core::CancelToken token;
  token.cancel();
  const placement::PlacementReport cancelled =
      placement::place_templates(loaded.scenario, loaded.free_spaces, 7, {}, core::StopCondition().cancelled_by(token));
  EXPECT_EQ(cancelled.status, planner::Status::cancelled);
  const placement::PlacementReport placed = placement::place_templates(loaded.scenario, loaded.free_spaces, 7);
  EXPECT_EQ(placed.status, planner::Status::solved);
  EXPECT_EQ(placed.placements.size(), 2u);
}

}  // namespace
}  // namespace itplan::test
