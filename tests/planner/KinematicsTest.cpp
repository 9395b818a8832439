// Agent types with a turning radius, planned end to end: the roadmaps,
// templates, search, smoothing and schedule all drive the type's curves, and
// the independent checker (support/PlanChecker.hpp) verifies every written
// step moves along the heading no tighter than the radius.
#include "support/FleetWorld.hpp"
#include "support/PlanJson.hpp"
#include "support/Planning.hpp"
#include "support/RandomWorlds.hpp"
#include "support/SolvedCases.hpp"

#include <itplan/io/ScenarioWriter.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace itplan::test {
namespace {

// Steps of a path (or trajectory) driven backwards: the chord points against the heading.
int reversing_steps(const nlohmann::json& path, std::size_t offset) {
  int n = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double x0 = path[k - 1][offset], y0 = path[k - 1][offset + 1], t0 = path[k - 1][offset + 2];
    const double x1 = path[k][offset], y1 = path[k][offset + 1], t1 = path[k][offset + 2];
    const double mean = t0 + 0.5 * geometry::angle_difference(t0, t1);
    n += (x1 - x0) * std::cos(mean) + (y1 - y0) * std::sin(mean) < -1e-9;
  }
  return n;
}

TEST(Kinematics, TheRiversTurningBoatBacksAndFillsAndTakesLongerThanAHolonomicOne) {
  const Planned turning = plan_scenario(example("river-turning"));
  ASSERT_EQ(turning.result.status, planner::Status::solved);
  EXPECT_TRUE(turning.check.ok()) << turning.check.str();
  const auto& boat = turning.json["tasks"][0]["subtasks"][1];
  ASSERT_EQ(boat["agent_type"], "boat");
  // A 10 m river is narrower than its 12 m U-turn: it reverses on the way.
  EXPECT_GT(reversing_steps(boat["path"], 0), 0);
  // Written one pose per resolution (0.1 m) along its curves.
  EXPECT_GT(boat["path"].size(), 60u);
  const Planned holonomic = plan_scenario(example("river"));
  ASSERT_EQ(holonomic.result.status, planner::Status::solved);
  EXPECT_GT(boat["duration"].get<double>(), holonomic.json["tasks"][0]["subtasks"][1]["duration"].get<double>());
  // The boat's trajectory in the schedule reverses too (its curve, not a turn on the spot).
  for (const auto& r : turning.json["schedule"]["robots"]) {
    if (r["robot"] == "boat1") {
      EXPECT_GT(reversing_steps(r["trajectory"], 1), 0);
    }
  }
}

// A river 16 m wide, a Dubins boat turning no tighter than 4 m (a U-turn
// takes 8 of the 16) that comes alongside its docks, heading along the
// bank, and a Reeds-Shepp truck on each bank. Joined by SE(2) distance,
// 1,500 samples planned 4 of these 10 seeds; joined by the cars' curves, all.
std::string narrow_river() {
  return "version: 1\nname: river16\nworld:\n  bounds: [0, 0, 100, 80]\n  default_terrain: land\n  terrain:\n"
         "    - kind: water\n      polygon: [[42, 0], [58, 0], [58, 80], [42, 80]]\n"
         "agent_types:\n"
         "  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5,\n"
         "          kinematics: {model: reeds_shepp, turning_radius: 3.0}}\n"
         "  boat: {terrain: [water], footprint: {box: [3.0, 1.2]}, speed: 2.0,\n"
         "         kinematics: {model: dubins, turning_radius: 4.0}}\n"
         "robots:\n  - {name: truck1, type: truck, start: [10, 30, 0]}\n"
         "  - {name: truck2, type: truck, start: [90, 50, 3.14159]}\n"
         "  - {name: boat1, type: boat, start: [50, 70, -1.5708]}\n"
         "templates:\n  dock:\n    handoff_cost: 4.0\n    participants:\n"
         "      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}\n"
         "      - {type: boat, start: [2.5, -8, 1.5708], goal: [2.5, 0, 1.5708]}\n"
         "placements:\n  - {template: dock, pose: [42, 30, 0]}\n  - {template: dock, pose: [58, 50, 3.14159]}\n"
         "tasks:\n  - {name: package, start: [5, 30], goal: [95, 50], radius: 1.0}\n"
         "planner: {samples: 1500, k: 10, template_samples: 60, resolution: 0.1}\n";
}

TEST(Kinematics, ADubinsBoatInANarrowRiverIsFoundForEverySeed) {
  const std::string river = narrow_river();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Planned p = plan_scenario(river, seed);
    ASSERT_EQ(p.result.status, planner::Status::solved) << "seed " << seed << ": " << p.result.tasks[0].message;
    EXPECT_TRUE(p.check.ok()) << "seed " << seed << p.check.str();
    EXPECT_EQ(p.types(), (std::vector<std::string>{"truck", "boat", "truck"})) << "seed " << seed;
  }
}

// examples/ferry-channel.yaml: a ferry that goes forward only, in a
// channel narrower than its U-turn, lies alongside both quays heading
// north. From its mooring north of them it runs south past the first quay
// into the turning basin (south of y = 30), turns there and comes back,
// for every seed; never astern, and the checker accepts every curve.
TEST(Kinematics, AFerryTurnsAtTheBasinOfAChannelTooNarrowToTurnIn) {
  const std::string ferry = example("ferry-channel");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Planned p = plan_scenario(ferry, seed);
    ASSERT_EQ(p.result.status, planner::Status::solved) << "seed " << seed << ": " << p.result.tasks[0].message;
    EXPECT_TRUE(p.check.ok()) << "seed " << seed << p.check.str();
    EXPECT_EQ(p.types(), (std::vector<std::string>{"truck", "ferry", "truck"})) << "seed " << seed;
    int ferries = 0;
    for (const auto& r : p.json["schedule"]["robots"]) {
      if (r["robot"] != "ferry1") continue;
      ++ferries;
      EXPECT_EQ(reversing_steps(r["trajectory"], 1), 0) << "seed " << seed;
      double south = 1e9;
      for (const auto& point : r["trajectory"]) south = std::min(south, point[2].get<double>());
      EXPECT_LT(south, 30.0) << "seed " << seed;
    }
    EXPECT_EQ(ferries, 1);
  }
}

// The same channel with 30 samples in all: too few for the sampled layer
// to join the quays for some seeds. The ferry's lattice joins them, and
// every seed plans, checked.
TEST(Kinematics, AFerryLayerTooSparseToJoinTheQuaysIsJoinedByItsLattice) {
  const std::string sparse = replaced(example("ferry-channel"), "  samples: 1500\n", "  samples: 30\n");
  int latticed = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Planned p = plan_scenario(sparse, seed);
    ASSERT_EQ(p.result.status, planner::Status::solved) << "seed " << seed << ": " << p.result.tasks[0].message;
    EXPECT_TRUE(p.check.ok()) << "seed " << seed << p.check.str();
    EXPECT_EQ(p.types(), (std::vector<std::string>{"truck", "ferry", "truck"})) << "seed " << seed;
    latticed += p.result.stats.lattice_states > 0;
  }
  EXPECT_GE(latticed, 3);
}

// The same river with the second dock on a pond of its own: no chain, and
// the message says which hand-off poses the boat's sampled layer left
// unjoined, with how many samples, rather than only that none was found.
TEST(Kinematics, AnInfeasibleTaskNamesTheHandoffPosesACarsLayerLeftUnjoined) {
  std::string pond = replaced(narrow_river(), "polygon: [[42, 0], [58, 0], [58, 80], [42, 80]]\n",
                              "polygon: [[42, 0], [58, 0], [58, 80], [42, 80]]\n"
                              "    - kind: water\n      polygon: [[72, 30], [82, 30], [82, 70], [72, 70]]\n");
  pond = replaced(pond, "{template: dock, pose: [58, 50, 3.14159]}", "{template: dock, pose: [72, 50, 0]}");
  pond = replaced(pond, "start: [90, 50, 3.14159]", "start: [90, 20, 3.14159]");
  const Planned p = plan_scenario(pond);
  ASSERT_EQ(p.result.status, planner::Status::infeasible);
  const std::string& message = p.result.tasks[0].message;
  EXPECT_NE(message.find("no chain of roadmaps"), std::string::npos) << message;
  EXPECT_NE(message.find("the layer of boat (turning no tighter than 4 m, 1500 samples) takes none of its robots to "
                         "its hand-off poses at placement 1:"),
            std::string::npos)
      << message;
  // Searched on its lattice from the pond's dock, which only the pond reaches.
  EXPECT_NE(message.find("found no way between them and its robots, so none exists whose poses lie on that lattice"),
            std::string::npos)
      << message;
  // The trucks, cars too, reach both their docks: nothing is said of their layer.
  EXPECT_EQ(message.find("the layer of truck"), std::string::npos) << message;
}

// A basin with a channel 6 m wide north of it that ends at the world's
// edge: narrower than the U-turn of a boat turning no tighter than 4 m.
// Docks on the basin's west and east banks, a truck on each side.
std::string dead_end_channel(const std::string& boat_heading) {
  return "version: 1\nname: dead-end\nworld:\n  bounds: [0, 0, 100, 80]\n  default_terrain: land\n  terrain:\n"
         "    - kind: water\n"
         "      polygon: [[30, 0], [70, 0], [70, 40], [53, 40], [53, 80], [47, 80], [47, 40], [30, 40]]\n"
         "agent_types:\n"
         "  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5,\n"
         "          kinematics: {model: reeds_shepp, turning_radius: 3.0}}\n"
         "  boat: {terrain: [water], footprint: {box: [3.0, 1.2]}, speed: 2.0,\n"
         "         kinematics: {model: dubins, turning_radius: 4.0}}\n"
         "robots:\n  - {name: truck1, type: truck, start: [10, 20, 0]}\n"
         "  - {name: truck2, type: truck, start: [90, 20, 3.14159]}\n"
         "  - {name: boat1, type: boat, start: [50, 70, " +
         boat_heading +
         "]}\n"
         "templates:\n  dock:\n    handoff_cost: 4.0\n    participants:\n"
         "      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}\n"
         "      - {type: boat, start: [2.5, -8, 1.5708], goal: [2.5, 0, 1.5708]}\n"
         "placements:\n  - {template: dock, pose: [30, 20, 0]}\n  - {template: dock, pose: [70, 20, 3.14159]}\n"
         "tasks:\n  - {name: package, start: [5, 20], goal: [95, 20], radius: 1.0}\n"
         "planner: {samples: 800, k: 10, template_samples: 60, resolution: 0.1}\n";
}

// Facing the dead end, the boat can never turn: the lattice, searched
// backward from each dock, expands everything that reaches it without
// meeting the boat, which proves there is no way on it. Facing the basin,
// the same world plans.
TEST(Kinematics, ABoatFacingTheDeadEndOfAChannelNarrowerThanItsUTurnIsProvenUnableToLeave) {
  const Planned stuck = plan_scenario(dead_end_channel("1.5708"));
  ASSERT_EQ(stuck.result.status, planner::Status::infeasible);
  const std::string& message = stuck.result.tasks[0].message;
  EXPECT_NE(message.find("the layer of boat (turning no tighter than 4 m, 800 samples) takes none of its robots to "
                         "its hand-off poses at placements 0, 1: a search of its state lattice (2 m spacing, 16 "
                         "headings, "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("so none exists whose poses lie on that lattice"), std::string::npos) << message;
  EXPECT_GT(stuck.result.stats.lattice_states, 0);
  EXPECT_EQ(stuck.json["stats"]["lattice_states"], stuck.result.stats.lattice_states);

  const Planned free = plan_scenario(dead_end_channel("-1.5708"));
  ASSERT_EQ(free.result.status, planner::Status::solved) << free.result.tasks[0].message;
  EXPECT_TRUE(free.check.ok()) << free.check.str();
}

TEST(Kinematics, ADubinsCarDrivesForwardRoundAnObstacle) {
  const std::string text =
      "version: 1\nname: yard\nworld:\n  bounds: [0, 0, 60, 40]\n  default_terrain: land\n  obstacles:\n"
      "    - polygon: [[25, 10], [35, 10], [35, 30], [25, 30]]\n"
      "agent_types:\n  car:\n    terrain: [land]\n    footprint: {box: [2.0, 1.0]}\n    speed: 2.0\n"
      "    kinematics: {model: dubins, turning_radius: 3.0}\n"
      "robots:\n  - {name: car1, type: car, start: [5, 20, 3.14159]}\n"
      "tasks:\n  - {name: parcel, start: [8, 20], goal: [52, 20]}\n"
      "planner: {samples: 300, k: 12}\n";
  const Planned p = plan_scenario(text);
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  for (const auto& sub : p.json["tasks"][0]["subtasks"]) EXPECT_EQ(reversing_steps(sub["path"], 0), 0);
  for (const auto& r : p.json["schedule"]["robots"]) EXPECT_EQ(reversing_steps(r["trajectory"], 1), 0);
  // The car starts facing away from the goal: it must turn round first, so the
  // plan costs more than the straight-line time even around the obstacle.
  EXPECT_GT(p.result.tasks[0].cost, 44.0 / 2.0);
}

// A fleet of cars: the archipelago's 18 trucks turn no tighter than 3 m and
// its 6 boats no tighter than 4 m (Reeds-Shepp: a boat comes to the dock
// bow first and backs off; forward only, it could never leave). Every
// payload is delivered, the schedule passes the checker with every step's
// curvature, and it is the same plan again.
TEST(Kinematics, AFleetOfTwentyFourCarsIsScheduledAndChecked) {
  scenario::Scenario world = bench::fleet_world({.robots = 24, .payloads = 6, .layout_seed = 3});
  for (auto& type : world.agent_types)
    type.kinematics = {geometry::MotionModel::reeds_shepp, type.name == "truck" ? 3.0 : 4.0};
  const std::string yaml = io::scenario_yaml(world);
  const Planned p = plan_scenario(yaml);
  for (const auto& t : p.result.tasks) EXPECT_EQ(t.status, planner::Status::solved) << t.message;
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.json["schedule"]["robots"].size(), 24u);
  EXPECT_GE(p.result.schedule.makespan, p.result.stats.makespan_bound.value);
  EXPECT_EQ(untimed(p.json), untimed(plan_scenario(yaml).json));
}

// Random rivers whose boat turns no tighter than a random radius (with
// reverse) and whose trucks are Reeds-Shepp cars: every plan passes the
// checker, curves and schedule included.
RC_SOLVED_PROP(KinematicsProperties, EveryPlanOnARandomRiverWithCarsPassesTheChecker) {
  std::string text = random_river();
  const int boat_radius = *rc::gen::inRange(2, 8), truck_radius = *rc::gen::inRange(2, 6);
  text = replaced(text, "footprint: {circle: 0.8}, speed: ",
                  "kinematics: {model: reeds_shepp, turning_radius: " + std::to_string(boat_radius) +
                      "}, footprint: {circle: 0.8}, speed: ");
  text = replaced(text, "footprint: {box: [2.0, 1.0]}, speed: 1.5}",
                  "footprint: {box: [2.0, 1.0]}, speed: 1.5, kinematics: {model: reeds_shepp, turning_radius: " +
                      std::to_string(truck_radius) + "}}");
  RC_LOG() << text;
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  if (!p.check.ok()) RC_FAIL(p.check.str());
  RC_TAG(p.json["status"].get<std::string>());
  return p.result.status == planner::Status::solved;
}

}  // namespace
}  // namespace itplan::test
