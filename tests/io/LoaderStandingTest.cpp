// What plan would trip on, caught by the loader at the offending entry: robots
// that start on top of each other, task points no type can stand near,
// placements whose participants cannot stand there, text that is not UTF-8,
// headings that look like degrees.
#include "support/ScenarioText.hpp"

namespace itplan::test {
namespace {

TEST(LoaderStanding, OverlappingStartsAreAnErrorAtTheLaterRobot) {
  const std::string text = insert_line(22, "  - {name: truck2, type: truck, start: [10.5, 30.2, 0.3]}");
  EXPECT_TRUE(rejects_at(text, 22, column_of(text, 22, "[10.5"),
                         "robot 'truck2' at [10.5, 30.2, 0.3] overlaps robot 'truck1' (robots[0])"));
}

TEST(LoaderStanding, StartsCloserThanTheResolutionAreAnError) {
  // Boxes 2 m long, side by side 1.05 m apart centre to centre: a 5 cm gap, under the 0.1 m resolution.
  const std::string text = insert_line(22, "  - {name: truck2, type: truck, start: [10, 31.05, 0]}");
  EXPECT_TRUE(rejects_at(text, 22, column_of(text, 22, "[10, 31.05"), "starts 0.05 m from robot 'truck1'"));
  // 0.2 m apart is enough.
  EXPECT_NO_THROW(
      io::load_scenario_text(insert_line(22, "  - {name: truck2, type: truck, start: [10, 31.2, 0]}"), "t"));
}

TEST(LoaderStanding, EveryOverlappingRobotIsReportedOnce) {
  std::string text = insert_line(22, "  - {name: truck2, type: truck, start: [10, 30.5, 0]}");
  text = insert_line(23, "  - {name: truck3, type: truck, start: [10, 29.5, 0]}", text);
  const auto errors = errors_of(text);
  int on22 = 0, on23 = 0;
  for (const auto& d : errors) {
    on22 += d.line == 22;
    on23 += d.line == 23;
  }
  EXPECT_EQ(on22, 1);
  EXPECT_EQ(on23, 1);
}

TEST(LoaderStanding, TaskPointInsideAnObstacleIsAnErrorAtThePoint) {
  // The obstacle spans [20, 25] x [20, 30]; a radius of 1 m around (22.5, 25) lies inside it.
  const std::string text = with_line(31, "  - {name: package, start: [22.5, 25], goal: [95, 30], radius: 1.0}");
  EXPECT_TRUE(rejects_at(text, 31, column_of(text, 31, "[22.5"),
                         "tasks[0].start: no agent type can stand within 1 m of (22.5, 25) (truck: "));
}

TEST(LoaderStanding, TaskPointNearAFreePlaceIsAccepted) {
  // The point is in the obstacle but 1 m from its edge a truck (box 2 x 1) fits within a 3 m radius.
  EXPECT_NO_THROW(io::load_scenario_text(
      with_line(31, "  - {name: package, start: [20.5, 25], goal: [95, 30], radius: 3.0}"), "t"));
}

TEST(LoaderStanding, PlacementWhoseParticipantCannotStandIsAnError) {
  // At x = 60 the dock's boat (2 m ahead of the placement) stands on land.
  const std::string text = with_line(29, "  - {template: dock, pose: [60, 30, 0]}");
  EXPECT_TRUE(
      rejects_at(text, 29, column_of(text, 29, "[60"),
                 "participant 1 (boat) of template 'dock' would hand over at [62, 30, 3.14159], where it cannot "
                 "stand: it stands on terrain 'land'"));
}

TEST(LoaderStanding, InvalidUtf8IsAnErrorAtItsByte) {
  const std::string text = with_line(20, "  - {name: tr\xff, type: truck, start: [10, 30, 0]}");
  EXPECT_TRUE(rejects_at(text, 20, 14, "expected UTF-8 text, found the byte 0xFF"));
  // Truncated and overlong sequences, and surrogates, are not UTF-8 either.
  for (const char* bad : {"\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"})
    EXPECT_TRUE(rejects_at(with_line(1, std::string("version: 1 # ") + bad), 1, 14, "expected UTF-8")) << bad;
  // Real UTF-8 (two-, three- and four-byte sequences) and a byte-order mark are fine.
  EXPECT_NO_THROW(io::load_scenario_text(
      "\xEF\xBB\xBF" + with_line(1, "version: 1 # \xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\xa2"), "t"));
  // Columns count from the first byte of the line, the byte-order mark included.
  EXPECT_TRUE(rejects_at("\xEF\xBB\xBF" + with_line(1, "version: 1 # \xff"), 1, 17, "expected UTF-8"));
}

TEST(LoaderStanding, DegreeLikeHeadingIsAWarningAndAnErrorWhenStrict) {
  const std::string text = with_line(20, "  - {name: truck1, type: truck, start: [10, 30, 90]}");
  const io::LoadedScenario loaded = io::load_scenario_text(text, "test.yaml");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(column_of(text, 20, "90]"), 49);
  EXPECT_EQ(loaded.warnings[0].str(),
            "test.yaml:20:49: warning: robots[0].start: heading 90 is more than a full turn: headings are in radians "
            "(90 degrees would be 1.5708)");
  const auto strict = errors_of(text, {.strict = true});
  ASSERT_EQ(strict.size(), 1u);
  EXPECT_EQ(strict[0].severity, scenario::Severity::error);
  // A heading within a turn (even a negative one) says nothing.
  EXPECT_TRUE(io::load_scenario_text(with_line(20, "  - {name: truck1, type: truck, start: [10, 30, -6.2]}"), "t")
                  .warnings.empty());
}

}  // namespace
}  // namespace itplan::test
