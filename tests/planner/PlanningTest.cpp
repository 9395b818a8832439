// The planner end to end on the paper's experiments and on scenarios that pin
// down its behaviour; every plan goes through the independent checker.
#include "support/Planning.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace itplan::test {
namespace {

using Types = std::vector<std::string>;

TEST(Planner, RiverCrossesByBoatWithTwoHandoffs) {
  const Planned p = plan_scenario(example("river"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.types(), (Types{"truck", "boat", "truck"}));
  const auto& subtasks = p.json["tasks"][0]["subtasks"];
  EXPECT_EQ(subtasks[0]["robot"], "truck1");
  EXPECT_EQ(subtasks[1]["robot"], "boat1");
  EXPECT_EQ(subtasks[2]["robot"], "truck2");
  EXPECT_EQ(subtasks[0]["handoff"]["placement"], 0);
  EXPECT_EQ(subtasks[1]["handoff"]["placement"], 1);
  EXPECT_EQ(p.json["stats"]["motion_queries"], 1);
}

TEST(Planner, FieldAndLakeAreSolved) {
  for (const char* name : {"field", "lake"}) {
    const Planned p = plan_scenario(example(name));
    EXPECT_EQ(p.result.status, planner::Status::solved) << name;
    EXPECT_TRUE(p.check.ok()) << name << p.check.str();
  }
}

TEST(Planner, SameSeedSamePlanByteForByteApartFromTimes) {
  auto without_times = [](nlohmann::json j) {
    for (const char* k : {"preprocessing_s", "planning_s", "templates_s", "roadmaps_s", "search_s", "auction_s",
                          "smoothing_s", "schedule_s"})
      j["stats"].erase(k);
    return j.dump();
  };
  const Planned a = plan_scenario(example("lake"), 11);
  const Planned b = plan_scenario(example("lake"), 11);
  EXPECT_EQ(without_times(a.json), without_times(b.json));
  const Planned c = plan_scenario(example("lake"), 12);
  EXPECT_NE(without_times(a.json), without_times(c.json));  // the seed matters
}

// Carts through a maze of walls on a fine resolution: long winding paths,
// whose smoothing takes most of the query.
std::string maze() {
  std::string walls;
  for (int i = 0, x = 10; x < 95; ++i, x += 8) {
    const int y0 = i % 2 == 0 ? 0 : 10, y1 = y0 + 50;
    walls += "    - polygon: [[" + std::to_string(x) + ", " + std::to_string(y0) + "], [" + std::to_string(x + 1) +
             ", " + std::to_string(y0) + "], [" + std::to_string(x + 1) + ", " + std::to_string(y1) + "], [" +
             std::to_string(x) + ", " + std::to_string(y1) + "]]\n";
  }
  return "version: 1\nname: maze\nworld:\n  bounds: [0, 0, 100, 60]\n  default_terrain: land\n  obstacles:\n" + walls +
         "agent_types:\n  cart:\n    terrain: [land]\n    footprint: {box: [2.0, 1.0]}\n    speed: 1.5\n"
         "    angular_speed: 1.0\n"
         "robots:\n  - {name: a, type: cart, start: [4, 30, 0]}\n  - {name: b, type: cart, start: [4, 20, 0]}\n"
         "tasks:\n  - {name: t1, start: [5, 40], goal: [97, 30]}\n  - {name: t2, start: [5, 15], goal: [97, 50]}\n"
         "planner: {samples: 1500, k: 10, resolution: 0.005}\n";
}

TEST(Planner, TheTimingFiguresArePartsOfTheQuerysTime) {
  // search_s, auction_s, smoothing_s and schedule_s are disjoint parts of
  // the query (plan.json's planning_s is their sum), so together they never
  // exceed its wall time; smoothing, most of it here, once counted in
  // search_s as well.
  const io::LoadedScenario loaded = io::load_scenario_text(maze(), "maze.yaml");
  planner::Planner planner(loaded.scenario, loaded.free_spaces, 1);
  planner.build();
  const auto t0 = std::chrono::steady_clock::now();
  const planner::PlanResult result = planner.plan();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(result.status, planner::Status::solved);
  const planner::PlanStats& st = result.stats;
  ASSERT_GT(st.smoothing.checks, 1000);  // smoothing has work to do
  EXPECT_LE(st.search_s + st.auction_s + st.smoothing_s + st.schedule_s, wall)
      << "search " << st.search_s << " s, auction " << st.auction_s << " s, smoothing " << st.smoothing_s
      << " s, schedule " << st.schedule_s << " s";
}

TEST(Planner, RiverWithoutBoatIsInfeasibleAndSaysWhy) {
  const std::string text = replaced(example("river"), "  - {name: boat1,  type: boat,  start: [50, 50, 1.5708]}\n", "");
  const Planned p = plan_scenario(text);
  EXPECT_EQ(p.result.status, planner::Status::infeasible);
  EXPECT_EQ(p.json["status"], "infeasible");
  EXPECT_TRUE(p.json["tasks"][0]["subtasks"].empty());
  EXPECT_NE(p.result.tasks[0].message.find("types without robots: boat"), std::string::npos)
      << p.result.tasks[0].message;
}

TEST(Planner, BoatThatCannotReachTheDocksCarriesNothing) {
  // The only boat floats in a pond of its own: the river's layer has no robot,
  // so no task flow may use it (and the auction never sees an unreachable subtask).
  std::string text =
      replaced(example("river"), "  obstacles:\n",
               "    - kind: water\n      polygon: [[10, 50], [20, 50], [20, 58], [10, 58]]\n  obstacles:\n");
  text = replaced(text, "start: [50, 50, 1.5708]", "start: [15, 54, 0]");
  const Planned p = plan_scenario(text);
  EXPECT_EQ(p.result.status, planner::Status::infeasible);
  EXPECT_EQ(p.json["stats"]["motion_queries"], 1);
}

TEST(Planner, OptionalCooperationIsUsedExactlyWhenItPays) {
  // A fast boat and a cheap hand-off: across the lake by boat.
  std::string cheap = replaced(example("lake"), "handoff_cost: 4.0", "handoff_cost: 0.5");
  cheap = replaced(cheap, "speed: 3.0", "speed: 6.0");
  const Planned by_boat = plan_scenario(cheap);
  ASSERT_EQ(by_boat.result.status, planner::Status::solved);
  EXPECT_TRUE(by_boat.check.ok()) << by_boat.check.str();
  EXPECT_EQ(by_boat.types(), (Types{"truck", "boat", "truck"}));
  // A hand-off dearer than driving around: one truck does it all.
  const Planned around = plan_scenario(replaced(example("lake"), "handoff_cost: 4.0", "handoff_cost: 500"));
  ASSERT_EQ(around.result.status, planner::Status::solved);
  EXPECT_TRUE(around.check.ok()) << around.check.str();
  EXPECT_EQ(around.types(), (Types{"truck"}));
  EXPECT_LT(by_boat.result.tasks[0].cost, around.result.tasks[0].cost);
}

const char* const kThreeTypes = R"(version: 1
name: yard
world:
  bounds: [0, 0, 100, 60]
  default_terrain: land
  terrain:
    - kind: yard
      polygon: [[0, 0], [15, 0], [15, 60], [0, 60]]
    - kind: water
      polygon: [[45, 0], [55, 0], [55, 60], [45, 60]]
agent_types:
  forklift: {terrain: [yard], footprint: {box: [1.5, 1.0]}, speed: 1.0}
  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}
  boat: {terrain: [water], footprint: {box: [3.0, 1.2]}, speed: 2.0}
robots:
  - {name: lift, type: forklift, start: [5, 10, 0]}
  - {name: truck1, type: truck, start: [30, 30, 0]}
  - {name: truck2, type: truck, start: [90, 30, 3.14159]}
  - {name: boat1, type: boat, start: [50, 50, 1.5708]}
templates:
  bay:
    handoff_cost: 2.0
    participants:
      - {type: forklift, start: [-6, 0, 0], goal: [-1.0, 0, 0]}
      - {type: truck, start: [7, 0, 3.14159], goal: [1.2, 0, 3.14159]}
  dock:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}
      - {type: boat, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}
placements:
  - {template: bay, pose: [15, 30, 0]}
  - {template: dock, pose: [45, 30, 0]}
  - {template: dock, pose: [55, 30, 3.14159]}
tasks:
  - {name: crate, start: [5, 30], goal: [95, 30]}
)";

TEST(Planner, ThreeAgentTypesAndTwoKindsOfTemplate) {
  const Planned p = plan_scenario(kThreeTypes);
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.types(), (Types{"forklift", "truck", "boat", "truck"}));
  EXPECT_EQ(p.json["tasks"][0]["subtasks"][0]["handoff"]["template"], "bay");
  EXPECT_EQ(p.json["tasks"][0]["subtasks"][1]["handoff"]["template"], "dock");
}

TEST(Planner, ScenarioCheckRefusesAPlacementWhoseParticipantCannotStand) {
  // The second dock stands on dry land: its boat pose is not on water. The
  // check that plan and validate run says so (the combined roadmap would only
  // warn and leave the placement without a hand-off).
  scenario::Scenario s = io::load_scenario_text(example("river"), "river.yaml").scenario;
  s.placements[1].pose = geometry::Pose2{70, 30, 3.14159};
  const scenario::ScenarioCheck check = scenario::check_scenario(s);
  ASSERT_FALSE(check.ok());
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_EQ(check.problems[0].path, "placements[1].pose");
  EXPECT_NE(check.problems[0].message.find("participant 1 (boat) of template 'dock' would hand over at [68, 30"),
            std::string::npos)
      << check.problems[0].message;
}

TEST(Planner, TwoTasksShareTheRobots) {
  const std::string text =
      replaced(example("river"), "tasks:\n", "tasks:\n  - {name: back, start: [95, 20], goal: [5, 20], radius: 1.0}\n");
  const Planned p = plan_scenario(text);
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.types(0), (Types{"truck", "boat", "truck"}));
  EXPECT_EQ(p.types(1), (Types{"truck", "boat", "truck"}));
  EXPECT_EQ(p.json["tasks"][0]["subtasks"][0]["robot"], "truck2");  // the task from the right bank first
}

TEST(Planner, AuctionThatCannotStaffASubtaskSearchesAgainThenSaysWhy) {
  // A wall splits the yard. The lazy roadmap joins both sides through unchecked
  // edges across the wall, so the search finds a flow on the east side; only
  // the auction, driving the west truck there, finds the wall. Each failure
  // takes that option out and searches again; the east task ends infeasible.
  // The west task after it is planned as usual.
  const std::string text =
      "version: 1\nname: wall\nworld:\n  bounds: [0, 0, 60, 30]\n  default_terrain: land\n  obstacles:\n"
      "    - polygon: [[29, 0], [31, 0], [31, 30], [29, 30]]\n"
      "agent_types:\n  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}\n"
      "robots:\n  - {name: west, type: truck, start: [10, 15, 0]}\n"
      "tasks:\n  - {name: east, start: [40, 15], goal: [55, 15]}\n  - {name: near, start: [5, 10], goal: [20, 20]}\n"
      "planner: {samples: 300, k: 15}\n";
  const Planned p = plan_scenario(text);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  ASSERT_EQ(p.result.tasks.size(), 2u);
  EXPECT_EQ(p.result.tasks[0].status, planner::Status::infeasible);
  EXPECT_GT(p.result.stats.motion_queries, 3);  // searched again after the auction failed
  EXPECT_EQ(p.result.tasks[1].status, planner::Status::solved) << p.result.tasks[1].message;
}

}  // namespace
}  // namespace itplan::test
