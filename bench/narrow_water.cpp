// Boats that cannot turn on the spot in narrow water (docs/performance.md,
// "Narrow water"): generated straight rivers 12 to 20 m wide, a boat that
// goes forward only (Dubins) turning no tighter than 3 to 5 m, coming
// alongside a dock on each bank (heading along it, either way), and a
// Reeds-Shepp truck on each bank. Each world is planned for several seeds
// at the default samples, and again with a holonomic boat: how many plan,
// and the planning time (build and plan) as a ratio to the holonomic boat's
// in the same run.
//
// Usage: itplan_bench_narrow_water [WORLDS [SEEDS [SAMPLES]]]   (default 20 x 10, the default samples)
#include "Help.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace itplan;

namespace {

struct River {
  double width, radius, dock_west, dock_east;
  bool west_north, east_north;  // the boat's heading at each dock
  double boat_y;
};

River river_of(std::uint64_t world) {
  core::Rng rng(1000 + world);
  River r{};
  r.width = rng.uniform(12.0, 20.0);
  r.radius = rng.uniform(3.0, 5.0);
  r.dock_west = rng.uniform(15.0, 65.0);
  r.dock_east = rng.uniform(15.0, 65.0);
  r.west_north = rng.uniform01() < 0.5;
  r.east_north = rng.uniform01() < 0.5;
  // Moored heading north, with room ahead to turn (at the river's end it could not).
  r.boat_y = rng.uniform(15.0, 65.0);
  return r;
}

// The world as a scenario: the river from x = 50 - w/2 to 50 + w/2 over 80 m.
std::string scenario_text(const River& r, bool dubins, long samples) {
  const double x0 = 50.0 - r.width / 2, x1 = 50.0 + r.width / 2;
  std::ostringstream s;
  s << "version: 1\nname: narrow\nworld:\n  bounds: [0, 0, 100, 80]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: [[" << x0 << ", 0], [" << x1 << ", 0], [" << x1 << ", 80], [" << x0
    << ", 80]]\n"
    << "agent_types:\n"
    << "  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5,\n"
    << "          kinematics: {model: reeds_shepp, turning_radius: 3.0}}\n"
    << "  boat: {terrain: [water], footprint: {box: [3.0, 1.2]}, speed: 2.0";
  if (dubins) s << ",\n         kinematics: {model: dubins, turning_radius: " << r.radius << "}";
  s << "}\n"
    << "robots:\n  - {name: truck1, type: truck, start: [10, " << r.dock_west << ", 0]}\n"
    << "  - {name: truck2, type: truck, start: [90, " << r.dock_east << ", 3.14159]}\n"
    << "  - {name: boat1, type: boat, start: [50, " << r.boat_y
    << ", 1.5708]}\n"
    // Docks on the west bank (placement heading east, into the water): the
    // boat 2.5 m off the bank heading north or south; the east bank mirrored.
    << "templates:\n"
    << "  north:\n    handoff_cost: 4.0\n    participants:\n"
    << "      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}\n"
    << "      - {type: boat, start: [2.5, -8, 1.5708], goal: [2.5, 0, 1.5708]}\n"
    << "  south:\n    handoff_cost: 4.0\n    participants:\n"
    << "      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}\n"
    << "      - {type: boat, start: [2.5, 8, -1.5708], goal: [2.5, 0, -1.5708]}\n"
    // A placement turned half round faces west: its "north" boat heads south.
    << "placements:\n  - {template: " << (r.west_north ? "north" : "south") << ", pose: [" << x0 << ", " << r.dock_west
    << ", 0]}\n"
    << "  - {template: " << (r.east_north ? "south" : "north") << ", pose: [" << x1 << ", " << r.dock_east
    << ", 3.14159]}\n"
    << "tasks:\n  - {name: package, start: [5, " << r.dock_west << "], goal: [95, " << r.dock_east
    << "], radius: 1.0}\n";
  if (samples > 0) s << "planner: {samples: " << samples << "}\n";
  return s.str();
}

struct Outcome {
  bool solved;
  double seconds;
  long samples;
  bool lattice;  // the boat's lattice was searched
  std::string message;
};

Outcome plan(const std::string& text, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const io::LoadedScenario loaded = io::load_scenario_text(text, "narrow.yaml");
  planner::Planner planner(loaded.scenario, loaded.free_spaces, seed);
  planner.build();
  const planner::PlanResult r = planner.plan();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string message;
  for (const auto& t : r.tasks) message += t.message;
  return {r.status == planner::Status::solved, seconds, loaded.scenario.planner.prm.samples, r.stats.lattice_states > 0,
          message};
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const int worlds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 10;
  const long samples_asked = argc > 3 ? std::atol(argv[3]) : 0;
  std::printf("%-5s %6s %6s %9s %9s %7s %7s %9s %9s %7s\n", "world", "width", "radius", "headings", "dubins", "lattice",
              "holo", "dubins_s", "holo_s", "ratio");
  int solved = 0, solved_holonomic = 0, runs = 0, latticed = 0;
  double total = 0.0, total_holonomic = 0.0, worst_ratio = 0.0;
  int worst_world = -1, worst_solved = seeds + 1;
  long samples = 0;
  for (int w = 0; w < worlds; ++w) {
    const River r = river_of(static_cast<std::uint64_t>(w));
    const std::string car = scenario_text(r, true, samples_asked), holonomic = scenario_text(r, false, samples_asked);
    int ok = 0, ok_holonomic = 0, lattice = 0;
    double t = 0.0, t_holonomic = 0.0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const Outcome a = plan(car, static_cast<std::uint64_t>(seed));
      const Outcome b = plan(holonomic, static_cast<std::uint64_t>(seed));
      ok += a.solved, ok_holonomic += b.solved, lattice += a.lattice;
      if (!a.solved) std::fprintf(stderr, "world %d seed %d: %s\n", w, seed, a.message.c_str());
      t += a.seconds, t_holonomic += b.seconds;
      samples = a.samples;
    }
    const double ratio = t / t_holonomic;
    std::printf("%-5d %6.1f %6.2f %4s/%-4s %6d/%-2d %7d %4d/%-2d %9.3f %9.3f %7.2f\n", w, r.width, r.radius,
                r.west_north ? "N" : "S", r.east_north ? "N" : "S", ok, seeds, lattice, ok_holonomic, seeds, t,
                t_holonomic, ratio);
    solved += ok, solved_holonomic += ok_holonomic, runs += seeds, latticed += lattice;
    total += t, total_holonomic += t_holonomic;
    worst_ratio = std::max(worst_ratio, ratio);
    if (ok < worst_solved) worst_solved = ok, worst_world = w;
  }
  std::printf(
      "case narrow_water: %d/%d planned with a Dubins boat (%d searched its lattice), %d/%d holonomic, at %ld "
      "samples; fewest in one world %d/%d (world %d); planning time ratio to the holonomic boat %.2f overall, worst "
      "world %.2f\n",
      solved, runs, latticed, solved_holonomic, runs, samples, worst_solved, seeds, worst_world,
      total / total_holonomic, worst_ratio);
  return 0;
}
