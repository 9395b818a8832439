// Every kind of bad input the loader must reject, each at its line and column.
#include "support/ScenarioText.hpp"

#include <algorithm>

namespace itplan::test {
namespace {

TEST(LoaderErrors, BaseScenarioIsValid) { EXPECT_NO_THROW(io::load_scenario_text(kBaseScenario, "base.yaml")); }

TEST(LoaderErrors, YamlSyntaxError) {
  const std::string text = "version: 1\nworld: {bounds: [0, 0, 1, 1]}}\n";
  EXPECT_TRUE(rejects_at(text, 2, 30, "invalid YAML"));
}

TEST(LoaderErrors, BadIndentation) {
  const std::string text = "version: 1\n  world: 2\n";
  EXPECT_TRUE(rejects_at(text, 2, 8, "invalid YAML"));
}

TEST(LoaderErrors, EmptyFile) {
  EXPECT_TRUE(rejects_at("", 1, 1, "the file is empty"));
  EXPECT_TRUE(rejects_at("# only a comment\n", 1, 1, "the file is empty"));
}

TEST(LoaderErrors, TopLevelNotAMapping) {
  EXPECT_TRUE(rejects_at("- version\n- 1\n", 1, 1, "expected a mapping, found a sequence of 2 items"));
  EXPECT_TRUE(rejects_at("just text\n", 1, 1, "expected a mapping, found the string 'just text'"));
}

TEST(LoaderErrors, WrongVersion) {
  const std::string text = with_line(1, "version: 2");
  EXPECT_TRUE(rejects_at(text, 1, 10, "unsupported version 2"));
}

TEST(LoaderErrors, MissingVersion) {
  const std::string text = with_line(1, "name: nameless");
  EXPECT_TRUE(rejects_at(text, 1, 1, "missing key 'version'"));
}

TEST(LoaderErrors, DuplicateKeyInMapping) {
  const std::string text = insert_line(4, "  bounds: [0, 0, 50, 50]");
  EXPECT_TRUE(rejects_at(text, 4, 3, "duplicate key 'bounds' (first given at line 3, column 3)"));
}

TEST(LoaderErrors, DuplicateKeyInFlowMapping) {
  const std::string text = with_line(20, "  - {name: truck1, type: truck, start: [10, 30, 0], name: again}");
  EXPECT_TRUE(rejects_at(text, 20, column_of(text, 20, "name", 2), "duplicate key 'name'"));
}

TEST(LoaderErrors, DuplicateAgentTypeName) {
  const std::string text = insert_line(15, "  truck: {terrain: [land], footprint: {circle: 1}, speed: 1}");
  EXPECT_TRUE(rejects_at(text, 15, 3, "duplicate key 'truck'"));
}

TEST(LoaderErrors, AParticipantsTypeListNamesKnownTypesOnce) {
  const std::string unknown = with_line(26, "      - {type: [truck, lory], start: [-8, 0, 0], goal: [-1.8, 0, 0]}");
  EXPECT_TRUE(rejects_at(unknown, 26, column_of(unknown, 26, "lory"),
                         "templates.dock.participants[0].type[1]: unknown agent type 'lory'; defined: truck, boat"));
  const std::string twice = with_line(26, "      - {type: [truck, truck], start: [-8, 0, 0], goal: [-1.8, 0, 0]}");
  EXPECT_TRUE(rejects_at(twice, 26, column_of(twice, 26, "truck", 2), "agent type 'truck' is listed twice"));
  const std::string empty = with_line(26, "      - {type: [], start: [-8, 0, 0], goal: [-1.8, 0, 0]}");
  EXPECT_TRUE(rejects_at(empty, 26, column_of(empty, 26, "[]"), "expected at least one agent type"));
  const std::string number = with_line(26, "      - {type: [truck, 3], start: [-8, 0, 0], goal: [-1.8, 0, 0]}");
  EXPECT_TRUE(rejects_at(number, 26, column_of(number, 26, "3]"), "unknown agent type '3'"));
}

TEST(LoaderErrors, ATypeListCloserThanTheResolutionAtTheHandOffIsRefusedByName) {
  // A second land type so long that it would stand on the boat at the interaction pose.
  std::string text = insert_line(15, "  lorry: {terrain: [land], footprint: {box: [7.0, 1.0]}, speed: 2}");
  text = with_line(27, "      - {type: [truck, lorry], start: [-8, 0, 0], goal: [-1.8, 0, 0]}", text);
  EXPECT_TRUE(rejects_at(text, 28, column_of(text, 28, "[2.0"),
                         "at their interaction poses participants 0 (lorry) and 1 (boat) are"));
}

TEST(LoaderErrors, DuplicateTemplateName) {
  const std::string text = insert_line(28, "  dock: {handoff_cost: 1, participants: []}");
  EXPECT_TRUE(rejects_at(text, 28, 3, "duplicate key 'dock'"));
}

TEST(LoaderErrors, DuplicateRobotName) {
  const std::string text = with_line(21, "  - {name: truck1, type: boat, start: [50, 50, 1.5708]}");
  EXPECT_TRUE(rejects_at(text, 21, column_of(text, 21, "truck1"), "robot 'truck1' is defined twice"));
}

TEST(LoaderErrors, UndefinedAgentTypeOfRobot) {
  const std::string text = with_line(21, "  - {name: boat1, type: submarine, start: [50, 50, 1.5708]}");
  EXPECT_TRUE(rejects_at(text, 21, column_of(text, 21, "submarine"), "unknown agent type 'submarine'"));
}

TEST(LoaderErrors, UndefinedAgentTypeOfParticipant) {
  const std::string text = with_line(27, "      - {type: ship, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}");
  EXPECT_TRUE(rejects_at(text, 27, column_of(text, 27, "ship"), "unknown agent type 'ship'"));
}

TEST(LoaderErrors, ParticipantsThatOverlapAtTheirInteractionPoses) {
  // The truck's front is at x = -0.8; the boat (radius 0.6) at -0.5 reaches -1.1.
  const std::string text = with_line(27, "      - {type: boat, start: [8, 0, 3.14159], goal: [-0.5, 0, 3.14159]}");
  EXPECT_TRUE(rejects_at(
      text, 27, column_of(text, 27, "[-0.5"),
      "at their interaction poses participants 0 (truck) and 1 (boat) are 0 m apart; robots handing over need "
      "more than the resolution (0.1 m) between them"));
}

TEST(LoaderErrors, UndefinedTemplate) {
  const std::string text = with_line(29, "  - {template: pier, pose: [45, 30, 0]}");
  EXPECT_TRUE(rejects_at(text, 29, column_of(text, 29, "pier"), "unknown template 'pier'; defined: dock"));
}

TEST(LoaderErrors, UndefinedTerrainKind) {
  const std::string text = with_line(16, "    terrain: [water, lava]");
  EXPECT_TRUE(
      rejects_at(text, 16, column_of(text, 16, "lava"), "unknown terrain kind 'lava'; the world has: land, water"));
}

TEST(LoaderErrors, UndefinedTerrainKindInAutoPlacement) {
  const std::string text = with_line(29, "  - {template: dock, auto: {count: 1, between: [land, sea]}}");
  EXPECT_TRUE(rejects_at(text, 29, column_of(text, 29, "sea"), "unknown terrain kind 'sea'"));
}

TEST(LoaderErrors, DetoursThatAreNotTrueOrFalseAreRejected) {
  const std::string text = kBaseScenario + std::string("  detours: often\n");
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_TRUE(rejects_at(text, line, column_of(text, line, "often"), "expected true or false, found 'often'"));
}

TEST(LoaderErrors, ANegativeReleaseIsRejectedWhereItStands) {
  const std::string text = with_line(31, "  - {name: package, start: [5, 30], goal: [95, 30], release: -5}");
  EXPECT_TRUE(
      rejects_at(text, 31, column_of(text, 31, "-5"), "expected a release time from 0 to 100000000 seconds, found -5"));
}

TEST(LoaderErrors, AnUnknownInsertionIsRejectedNamingTheChoices) {
  const std::string text = kBaseScenario + std::string("  insertion: fifo\n");
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_TRUE(rejects_at(text, line, column_of(text, line, "fifo"), "expected 'regret' or 'order', found 'fifo'"));
}

TEST(LoaderErrors, NotANumberIsRejected) {
  const std::string text = with_line(14, "    speed: .nan");
  EXPECT_TRUE(rejects_at(text, 14, 12, "expected a finite number, found '.nan'"));
}

TEST(LoaderErrors, InfinityIsRejected) {
  const std::string text = with_line(3, "  bounds: [0, 0, .inf, 60]");
  EXPECT_TRUE(rejects_at(text, 3, column_of(text, 3, ".inf"), "expected a finite number, found '.inf'"));
}

TEST(LoaderErrors, OverflowingNumberIsRejected) {
  const std::string text = with_line(24, "    handoff_cost: 1e999");
  EXPECT_TRUE(rejects_at(text, 24, 19, "out of the range of a double"));
}

TEST(LoaderErrors, StringWhereNumberBelongs) {
  const std::string text = with_line(14, "    speed: fast");
  EXPECT_TRUE(rejects_at(text, 14, 12, "expected a number, found 'fast'"));
}

TEST(LoaderErrors, QuotedNumberIsAString) {
  const std::string text = with_line(14, "    speed: \"1.5\"");
  EXPECT_TRUE(rejects_at(text, 14, 12, "expected a number, found the string '1.5'"));
}

TEST(LoaderErrors, PoseOfWrongLength) {
  const std::string text = with_line(20, "  - {name: truck1, type: truck, start: [10, 30]}");
  EXPECT_TRUE(rejects_at(text, 20, column_of(text, 20, "[10"),
                         "robots[0].start: expected a pose [x, y, theta] (3 numbers), found a sequence of 2 items"));
}

TEST(LoaderErrors, PointOfWrongLength) {
  const std::string text = with_line(31, "  - {name: package, start: [5, 30, 0], goal: [95, 30], radius: 1.0}");
  EXPECT_TRUE(rejects_at(text, 31, column_of(text, 31, "[5"), "tasks[0].start: expected a point [x, y] (2 numbers)"));
}

TEST(LoaderErrors, PolygonWithTooFewDistinctPoints) {
  const std::string text = with_line(9, "    - polygon: [[20, 20], [25, 20], [20, 20]]");
  EXPECT_TRUE(rejects_at(text, 9, column_of(text, 9, "[[") + 1, "at least 3 distinct points, found 2"));
}

TEST(LoaderErrors, PolygonWithZeroArea) {
  const std::string text = with_line(9, "    - polygon: [[20, 20], [25, 20], [30, 20]]");
  EXPECT_TRUE(rejects_at(text, 9, column_of(text, 9, "[[") + 1, "zero area"));
}

TEST(LoaderErrors, SelfIntersectingPolygon) {
  // A bow tie: edge 1-2 crosses edge 3-0; the error points at point 3.
  const std::string text = with_line(9, "    - polygon: [[20, 20], [25, 20], [20, 30], [25, 30]]");
  EXPECT_TRUE(rejects_at(text, 9, column_of(text, 9, "[25, 30]"), "not simple: edge 1-2 meets edge 3-0"));
}

TEST(LoaderErrors, SelfIntersectingHole) {
  const std::string text = insert_line(8, "      holes: [[[46, 10], [50, 10], [46, 14], [50, 14]]]");
  EXPECT_TRUE(
      rejects_at(text, 8, column_of(text, 8, "[50, 14]"), "world.terrain[0].holes[0][3]: the polygon is not simple"));
}

TEST(LoaderErrors, InvertedBounds) {
  const std::string text = with_line(3, "  bounds: [100, 0, 0, 60]");
  EXPECT_TRUE(rejects_at(text, 3, 11, "expected xmin < xmax and ymin < ymax, found [100, 0, 0, 60]"));
}

TEST(LoaderErrors, ZeroSizeBounds) {
  const std::string text = with_line(3, "  bounds: [0, 0, 100, 0]");
  EXPECT_TRUE(rejects_at(text, 3, 11, "expected xmin < xmax and ymin < ymax"));
}

TEST(LoaderErrors, GeometryOutsideBounds) {
  const std::string text = with_line(9, "    - polygon: [[20, 20], [125, 20], [25, 30], [20, 30]]");
  EXPECT_TRUE(rejects_at(text, 9, column_of(text, 9, "[125"), "point (125, 20) lies outside the world bounds"));
}

TEST(LoaderErrors, NonPositiveBoxSize) {
  const std::string text = with_line(13, "    footprint: {box: [0, 1.0]}");
  EXPECT_TRUE(rejects_at(text, 13, column_of(text, 13, "[0"), "expected a positive length and width"));
}

TEST(LoaderErrors, NonPositiveCircle) {
  const std::string text = with_line(17, "    footprint: {circle: -0.6}");
  EXPECT_TRUE(rejects_at(text, 17, column_of(text, 17, "-0.6"), "expected a positive radius, found -0.6"));
}

TEST(LoaderErrors, ConcavePolygonFootprint) {
  const std::string text = with_line(17, "    footprint: {polygon: [[-1, -1], [1, -1], [0, 0], [1, 1], [-1, 1]]}");
  EXPECT_TRUE(rejects_at(text, 17, column_of(text, 17, "[[-1"), "expected a convex polygon"));
}

TEST(LoaderErrors, NonPositiveSpeed) {
  const std::string text = with_line(14, "    speed: 0");
  EXPECT_TRUE(rejects_at(text, 14, 12, "expected a positive speed, found 0"));
}

TEST(LoaderErrors, NonPositiveAngularSpeed) {
  const std::string text = insert_line(15, "    angular_speed: -1");
  EXPECT_TRUE(rejects_at(text, 15, 20, "expected a positive angular speed, found -1"));
}

TEST(LoaderErrors, NonPositiveResolution) {
  const std::string text = insert_line(34, "  resolution: 0");
  EXPECT_TRUE(rejects_at(text, 34, 15, "expected a positive resolution, found 0"));
}

TEST(LoaderErrors, ResolutionTooFineForTheWorld) {
  const std::string text = insert_line(34, "  resolution: 1e-6");
  EXPECT_TRUE(rejects_at(text, 34, 15, "is too fine for the world"));
}

TEST(LoaderErrors, NegativeHandoffCost) {
  const std::string text = with_line(24, "    handoff_cost: -4");
  EXPECT_TRUE(rejects_at(text, 24, 19, "expected a hand-off cost of 0 or more, found -4"));
}

TEST(LoaderErrors, NonPositiveCount) {
  const std::string text = with_line(33, "  samples: 0");
  EXPECT_TRUE(rejects_at(text, 33, 12, "expected a count from 1 to 1000000, found 0"));
}

TEST(LoaderErrors, FileOverTheSizeLimitIsRefusedBeforeParsing) {
  // Comments only: parsing would be cheap, but the size alone decides.
  std::string text = kBaseScenario;
  while (text.size() <= io::kMaxScenarioBytes) text += "# " + std::string(1000, 'x') + "\n";
  EXPECT_TRUE(rejects_at(text, 1, 1, "the file is larger than 4 MiB"));
  text.resize(io::kMaxScenarioBytes);
  text.back() = '\n';
  EXPECT_NO_THROW(io::load_scenario_text(text, "t"));
}

TEST(LoaderErrors, CountLargeEnoughToExhaustMemory) {
  EXPECT_TRUE(rejects_at(with_line(33, "  samples: 2000000000"), 33, 12, "expected a count from 1 to 1000000"));
  EXPECT_TRUE(rejects_at(with_line(33, "  samples: 99999999999999999999999"), 33, 12, "too large"));
  EXPECT_TRUE(rejects_at(with_line(33, "  k: 100000"), 33, 6, "expected a count from 1 to 1000"));
  EXPECT_TRUE(rejects_at(with_line(33, "  template_samples: 10000000"), 33, 21, "expected a count from 1 to 100000"));
  const std::string automatic = with_line(29, "  - {template: dock, auto: {count: 5000, between: [land, water]}}");
  EXPECT_TRUE(rejects_at(automatic, 29, column_of(automatic, 29, "5000"), "expected a count from 1 to 1000"));
}

TEST(LoaderErrors, CountThatIsNotAnInteger) {
  EXPECT_TRUE(rejects_at(with_line(33, "  samples: 12.5"), 33, 12, "expected an integer, found '12.5'"));
}

TEST(LoaderErrors, RobotStartInObstacle) {
  const std::string text = with_line(20, "  - {name: truck1, type: truck, start: [22, 25, 0]}");
  EXPECT_TRUE(rejects_at(text, 20, column_of(text, 20, "[22"), "the footprint touches obstacle 0"));
}

TEST(LoaderErrors, RobotStartOnWrongTerrain) {
  const std::string text = with_line(21, "  - {name: boat1, type: boat, start: [30, 50, 1.5708]}");
  EXPECT_TRUE(rejects_at(text, 21, column_of(text, 21, "[30"),
                         "it stands on terrain 'land', where agent type 'boat' may not go (allowed: water)"));
}

TEST(LoaderErrors, RobotFootprintReachingOntoWrongTerrain) {
  const std::string text = with_line(20, "  - {name: truck1, type: truck, start: [44.5, 30, 0]}");
  EXPECT_TRUE(rejects_at(text, 20, column_of(text, 20, "[44.5"), "the footprint reaches onto terrain 'water'"));
}

TEST(LoaderErrors, RobotFootprintCrossingBounds) {
  const std::string text = with_line(20, "  - {name: truck1, type: truck, start: [10, 0.2, 0]}");
  EXPECT_TRUE(rejects_at(text, 20, column_of(text, 20, "[10"), "the footprint crosses the world bounds"));
}

TEST(LoaderErrors, TaskPointOutsideBounds) {
  const std::string text = with_line(31, "  - {name: package, start: [5, 30], goal: [95, 61], radius: 1.0}");
  EXPECT_TRUE(rejects_at(text, 31, column_of(text, 31, "[95"), "point (95, 61) lies outside the world bounds"));
}

TEST(LoaderErrors, NestingTooDeep) {
  const std::string text =
      std::string(kBaseScenario) + "extra: " + std::string(100, '[') + std::string(100, ']') + "\n";
  // The value of `extra` is at depth 1, so the 65th bracket is the first too deep.
  EXPECT_TRUE(rejects_at(text, 34, 8 + 64, "nesting deeper than 64 levels"));
}

TEST(LoaderErrors, NestingDeepEnoughToOverflowAStack) {
  const std::string text = "version: 1\nx: " + std::string(200000, '[') + std::string(200000, ']') + "\n";
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_NE(errors[0].message.find("nesting deeper than"), std::string::npos) << errors[0].str();
}

TEST(LoaderErrors, AliasesThatExpandBeyondTheFileAreRejected) {
  std::string text = "version: 1\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 30; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("expands to more nodes"), std::string::npos) << errors[0].str();
}

TEST(LoaderErrors, NulByte) {
  std::string text = kBaseScenario;
  text[text.find("speed: 2.0")] = '\0';
  EXPECT_TRUE(rejects_at(text, 18, 1, "NUL byte"));
}

TEST(LoaderErrors, MultipleDocuments) {
  EXPECT_TRUE(
      rejects_at(std::string(kBaseScenario) + "---\nversion: 1\n", 1, 1, "expected one YAML document, found 2"));
}

TEST(LoaderErrors, MissingRequiredKeys) {
  const std::string text = with_line(3, "  size: [0, 0, 100, 60]");
  EXPECT_TRUE(rejects_at(text, 3, 3, "world: missing key 'bounds'"));
  EXPECT_TRUE(rejects_at(with_line(14, "    sped: 1.5"), 12, 5, "agent_types.truck: missing key 'speed'"));
}

TEST(LoaderErrors, ExactlyOnePoseOrAuto) {
  const std::string both =
      with_line(29, "  - {template: dock, pose: [45, 30, 0], auto: {count: 1, between: [land, water]}}");
  EXPECT_TRUE(rejects_at(both, 29, 5, "expected exactly one of 'pose' and 'auto'"));
  const std::string neither = with_line(29, "  - {template: dock}");
  EXPECT_TRUE(rejects_at(neither, 29, 5, "missing key 'pose'"));
}

TEST(LoaderErrors, UnknownSearchAlgorithm) {
  const std::string text = insert_line(34, "  search: bfs");
  EXPECT_TRUE(rejects_at(text, 34, 11, "expected 'astar' or 'dijkstra', found 'bfs'"));
}

TEST(LoaderErrors, TooFewParticipants) {
  std::string text = with_line(27, "");
  EXPECT_TRUE(rejects_at(text, 26, 7, "expected 2 to 16 participants, found 1"));
}

TEST(LoaderErrors, EveryProblemIsReportedInOneRun) {
  std::string text = with_line(14, "    speed: .nan");                                             // value
  text = with_line(21, "  - {name: boat1, type: submarine, start: [50, 50, 1.5708]}", text);       // reference
  text = with_line(31, "  - {name: package, start: [5, 30], goal: [95, 61], radius: 1.0}", text);  // geometry
  text = with_line(33, "  samples: -3", text);                                                     // count
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].line, 14);
  EXPECT_EQ(errors[1].line, 21);
  EXPECT_EQ(errors[2].line, 31);
  EXPECT_EQ(errors[3].line, 33);
}

TEST(LoaderErrors, DefaultsAfterAFailedValueRaiseNoFurtherErrors) {
  // The start fails to load; it must not also be reported as invalid for the robot's type.
  const auto errors = errors_of(with_line(20, "  - {name: truck1, type: truck, start: [10, x, 0]}"));
  ASSERT_EQ(errors.size(), 1u) << errors.at(0).str();
  EXPECT_NE(errors[0].message.find("expected a number, found 'x'"), std::string::npos);
}

TEST(LoaderErrors, MessageFormat) {
  const auto errors = errors_of(with_line(14, "    speed: 0"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(), "test.yaml:14:12: error: agent_types.truck.speed: expected a positive speed, found 0");
}

}  // namespace
}  // namespace itplan::test

namespace itplan::test {
namespace {

// yaml-cpp 0.7 (Debian 12) loops forever, allocating, on a stray comma
// (jbeder/yaml-cpp#1040, fixed upstream by #1319); found by our fuzzer.
TEST(LoaderErrors, StrayCommaThatLoopsYamlCpp07) {
  EXPECT_TRUE(rejects_at(",", 1, 1, "invalid YAML: the parser produced more nodes than the text holds"));
  EXPECT_TRUE(rejects_at("\n,\n", 2, 1, "invalid YAML"));
  const std::string text = with_line(33, ",");
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("invalid YAML"), std::string::npos) << errors[0].str();
}

TEST(LoaderErrors, KinematicsNamesItsModelAndRadius) {
  // Line 15 is "    speed: 1.5" of the truck; kinematics follow it.
  const auto with = [](const std::string& line) { return insert_line(15, line); };
  EXPECT_TRUE(rejects_at(with("    kinematics: {model: bicycle, turning_radius: 2}"), 15, 25,
                         "expected holonomic, dubins or reeds_shepp, found 'bicycle'"));
  EXPECT_TRUE(rejects_at(with("    kinematics: {model: dubins}"), 15, 17, "missing key 'turning_radius'"));
  EXPECT_TRUE(rejects_at(with("    kinematics: {model: holonomic, turning_radius: 2}"), 15, 52,
                         "a holonomic type has no turning radius"));
  EXPECT_TRUE(rejects_at(with("    kinematics: {turning_radius: 2}"), 15, 17, "missing key 'model'"));
  EXPECT_TRUE(rejects_at(with("    kinematics: {model: reeds_shepp, turning_radius: 0.001}"), 15, 54,
                         "expected a turning radius of at least"));
  EXPECT_TRUE(rejects_at(with("    kinematics: {model: reeds_shepp, turning_radius: 500}"), 15, 54,
                         "no larger than the world's diagonal"));
  EXPECT_NO_THROW(io::load_scenario_text(with("    kinematics: {model: dubins, turning_radius: 4}"), "car.yaml"));
}

}  // namespace
}  // namespace itplan::test
