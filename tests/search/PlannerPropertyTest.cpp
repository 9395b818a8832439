// Properties of the planner over seeds and randomised worlds.
#include "support/Planning.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <sstream>

namespace itplan::test {
namespace {

RC_GTEST_PROP(PlannerProperties, AStarAndDijkstraFindTheSameCost, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000000);
  const std::string river = example("river");
  const Planned astar = plan_scenario(river, seed);
  const Planned dijkstra = plan_scenario(replaced(river, "search: astar", "search: dijkstra"), seed);
  RC_ASSERT(astar.result.status == dijkstra.result.status);
  if (astar.result.status == search::Status::solved)
    RC_ASSERT(std::abs(astar.result.tasks[0].cost - dijkstra.result.tasks[0].cost) < 1e-9);
}

// A river of random position and width, random obstacles on the banks, docks
// at random heights, robots at random valid places.
std::string random_river() {
  const int x0 = *rc::gen::inRange(30, 60), width = *rc::gen::inRange(6, 15);
  const int dock_left = *rc::gen::inRange(8, 52), dock_right = *rc::gen::inRange(8, 52);
  std::ostringstream s;
  s << "version: 1\nname: random\nworld:\n  bounds: [0, 0, 100, 60]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: [[" << x0 << ", 0], [" << x0 + width << ", 0], [" << x0 + width << ", 60], ["
    << x0 << ", 60]]\n  obstacles:\n";
  const int obstacles = *rc::gen::inRange(0, 4);
  for (int i = 0; i < obstacles; ++i) {
    const int ox = *rc::gen::inRange(12, x0 - 8), oy = *rc::gen::inRange(5, 50);
    s << "    - polygon: [[" << ox << ", " << oy << "], [" << ox + 4 << ", " << oy << "], [" << ox + 4 << ", " << oy + 5
      << "], [" << ox << ", " << oy + 5 << "]]\n";
  }
  s << "agent_types:\n  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}\n"
    << "  boat: {terrain: [water], footprint: {circle: 0.8}, speed: " << *rc::gen::inRange(1, 5) << "}\n"
    << "robots:\n  - {name: t1, type: truck, start: [6, " << *rc::gen::inRange(5, 55) << ", 0]}\n"
    << "  - {name: t2, type: truck, start: [94, " << *rc::gen::inRange(5, 55) << ", 0]}\n"
    << "  - {name: b1, type: boat, start: [" << x0 + width / 2.0 << ", " << *rc::gen::inRange(5, 55) << ", 1]}\n";
  // Idle robots about the docks that may stand in the way, one lattice cell each.
  const int idle = *rc::gen::inRange(0, 4);
  for (int i = 0; i < idle; ++i) {
    const bool west = *rc::gen::inRange(0, 2) == 0;
    s << "  - {name: idle" << i << ", type: truck, start: [" << (west ? x0 - 3 - 3 * (i % 2) : x0 + width + 3 + 3 * (i % 2))
      << ", " << 6 + 12 * i << ", " << *rc::gen::inRange(-3, 4) << "]}\n";
  }
  s << "templates:\n  dock:\n    handoff_cost: " << *rc::gen::inRange(0, 6) << "\n    participants:\n"
    << "      - {type: truck, start: [-8, 0, 0], goal: [-1.5, 0, 0]}\n"
    << "      - {type: boat, start: [6, 0, 3.14159], goal: [1.5, 0, 3.14159]}\n"
    << "placements:\n  - {template: dock, pose: [" << x0 << ", " << dock_left << ", 0]}\n"
    << "  - {template: dock, pose: [" << x0 + width << ", " << dock_right << ", 3.14159]}\n"
    << "tasks:\n  - {name: p, start: [3, 30], goal: [97, 30]}\n"
    << "planner: {samples: 250}\n";
  return s.str();
}

RC_GTEST_PROP(PlannerProperties, EveryPlanOnARandomRiverPassesTheChecker, ()) {
  const std::string text = random_river();
  RC_LOG() << text;
  try {
    io::load_scenario_text(text, "river.yaml");
  } catch (const io::InputError&) {
    RC_DISCARD("an idle truck on an obstacle");
  }
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  if (!p.check.ok()) RC_FAIL(p.check.str());
  RC_TAG(p.json["status"].get<std::string>(), p.json["stats"]["give_ways"].get<int>() > 0 ? "gave way" : "");
  if (p.result.status == search::Status::solved) {
    RC_ASSERT(p.types().size() == 3u);  // the river is always crossed by boat
    RC_ASSERT(p.types()[1] == "boat");
  }
}

// A field of random obstacles with 2 to 6 trucks and carts at random places
// and 2 or 3 payloads between random points: robots share the tasks and
// cross each other's ways.
std::string random_yard() {
  std::ostringstream s;
  s << "version: 1\nname: yard\nworld:\n  bounds: [0, 0, 50, 30]\n  default_terrain: land\n  obstacles:\n";
  const int obstacles = *rc::gen::inRange(1, 5);
  for (int i = 0; i < obstacles; ++i) {
    const int ox = *rc::gen::inRange(8, 40), oy = *rc::gen::inRange(3, 24);
    s << "    - polygon: [[" << ox << ", " << oy << "], [" << ox + 3 << ", " << oy << "], [" << ox + 3 << ", " << oy + 4
      << "], [" << ox << ", " << oy + 4 << "]]\n";
  }
  s << "agent_types:\n  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}\n"
    << "  cart: {terrain: [land], footprint: {circle: 0.5}, speed: 1.0, angular_speed: 2.0}\n"
    << "robots:\n";
  // Starts on a lattice of 4 m cells left of the obstacles, so that they never overlap.
  const int robots = *rc::gen::inRange(2, 7);
  for (int i = 0; i < robots; ++i) {
    s << "  - {name: r" << i << ", type: " << (*rc::gen::inRange(0, 3) == 0 ? "cart" : "truck") << ", start: ["
      << 2 + 4 * (i % 2) << ", " << 3 + 4 * i << ", " << *rc::gen::inRange(-3, 4) << "]}\n";
  }
  s << "templates:\n  meet:\n    handoff_cost: " << *rc::gen::inRange(1, 5) << "\n    participants:\n"
    << "      - {type: truck, start: [-6, 0, 0], goal: [-1.5, 0, 0]}\n"
    << "      - {type: cart, start: [6, 0, 3.14159], goal: [1.5, 0, 3.14159]}\n"
    << "placements:\n  - {template: meet, pose: [" << *rc::gen::inRange(15, 35) << ", " << *rc::gen::inRange(5, 25)
    << ", 0]}\ntasks:\n";
  const int tasks = *rc::gen::inRange(2, 4);
  for (int i = 0; i < tasks; ++i) {
    s << "  - {name: p" << i << ", start: [" << *rc::gen::inRange(12, 48) << ", " << *rc::gen::inRange(2, 28)
      << "], goal: [" << *rc::gen::inRange(12, 48) << ", " << *rc::gen::inRange(2, 28) << "], radius: 1.5}\n";
  }
  s << "planner: {samples: 300}\n";
  return s.str();
}

RC_GTEST_PROP(PlannerProperties, EveryScheduleInARandomYardPassesTheChecker, ()) {
  const std::string text = random_yard();
  RC_LOG() << text;
  try {
    io::load_scenario_text(text, "yard.yaml");
  } catch (const io::InputError&) {
    RC_DISCARD("a payload inside an obstacle");
  }
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  if (!p.check.ok()) RC_FAIL(p.check.str());
  // How often the schedule, rather than the roadmap, is what fails.
  bool unschedulable = false;
  for (const auto& t : p.result.tasks)
    unschedulable = unschedulable || t.message.find("no collision-free") != std::string::npos;
  RC_TAG(p.json["status"].get<std::string>(), unschedulable ? "unschedulable" : "");
  // Every solved task is in the schedule, delivered by its last subtask's robot.
  for (const auto& t : p.json["tasks"]) {
    if (t["status"] != "solved") continue;
    bool delivered = false;
    for (const auto& e : p.json["schedule"]["events"])
      delivered = delivered || (e["task"] == t["task"] && e["event"] == "dropoff" &&
                                e["robot"] == t["subtasks"].back()["robot"]);
    RC_ASSERT(delivered);
  }
}

}  // namespace
}  // namespace itplan::test
