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
    << "  - {name: b1, type: boat, start: [" << x0 + width / 2.0 << ", " << *rc::gen::inRange(5, 55) << ", 1]}\n"
    << "templates:\n  dock:\n    handoff_cost: " << *rc::gen::inRange(0, 6) << "\n    participants:\n"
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
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  RC_LOG() << text;
  if (!p.check.ok()) RC_FAIL(p.check.str());
  if (p.result.status == search::Status::solved) {
    RC_ASSERT(p.types().size() == 3u);  // the river is always crossed by boat
    RC_ASSERT(p.types()[1] == "boat");
  }
}

}  // namespace
}  // namespace itplan::test
