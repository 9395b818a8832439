// Randomised scenarios for property tests, drawn with rapidcheck's generators
// (call them inside a property). Each returns a scenario that loads: a draw
// that does not is discarded.
#pragma once

#include <itplan/io/ScenarioLoader.hpp>

#include <rapidcheck.h>

#include <sstream>
#include <string>

namespace itplan::test {

// Discards the case unless `text` loads; `why` says how a draw can fail to.
inline std::string loadable(std::string text, const char* why) {
  try {
    io::load_scenario_text(text, "random.yaml");
  } catch (const io::InputError&) {
    RC_DISCARD(why);
  }
  return text;
}

// A river of random position and width, random obstacles on the banks, docks
// at random heights, robots at random valid places.
inline std::string random_river() {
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
    s << "  - {name: idle" << i << ", type: truck, start: ["
      << (west ? x0 - 3 - 3 * (i % 2) : x0 + width + 3 + 3 * (i % 2)) << ", " << 6 + 12 * i << ", "
      << *rc::gen::inRange(-3, 4) << "]}\n";
  }
  s << "templates:\n  dock:\n    handoff_cost: " << *rc::gen::inRange(0, 6) << "\n    participants:\n"
    << "      - {type: truck, start: [-8, 0, 0], goal: [-1.5, 0, 0]}\n"
    << "      - {type: boat, start: [6, 0, 3.14159], goal: [1.5, 0, 3.14159]}\n"
    << "placements:\n  - {template: dock, pose: [" << x0 << ", " << dock_left << ", 0]}\n"
    << "  - {template: dock, pose: [" << x0 + width << ", " << dock_right << ", 3.14159]}\n"
    << "tasks:\n  - {name: p, start: [3, 30], goal: [97, 30]}\n"
    << "planner: {samples: 250}\n";
  return loadable(s.str(), "an idle truck on an obstacle");
}

// A field of random obstacles with 2 to 6 trucks and carts at random places
// and 2 or 3 payloads between random points: robots share the tasks and
// cross each other's ways.
inline std::string random_yard() {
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
  return loadable(s.str(), "a payload inside an obstacle");
}

}  // namespace itplan::test
