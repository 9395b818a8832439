// Automatic placement measured (docs/design.md, placement): for the river and lake examples and
// generated worlds with irregular shorelines (a lake, a bend, an island), the
// planned cost of the automatic placements against (a) the examples' hand
// placements, (b) the best of a dense search over the stations (every
// station, every pair: the limit) and (c) random valid stations; and the
// time of automatic placement for K = 1 to 4 docks.
//
//   build/bench/itplan_bench_placement [examples]
//
// Costs are planned, not estimated: each placement is resolved, then planned
// with the Interaction Templates planner on the same seed.
#include "Help.hpp"

#include "support/PlacementWorlds.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Run.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace itplan;
using bench::kTeam;
using bench::polygon;
using bench::tips_lake;
constexpr double kPi = std::numbers::pi;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A lake with a wavy shore between the start and the goal; land around it.
std::string wavy_lake(int docks) {
  std::vector<std::pair<double, double>> lake;
  for (int i = 0; i < 72; ++i) {
    const double a = i * 2 * kPi / 72;
    const double r = 1.0 + 0.18 * std::sin(3 * a + 0.7) + 0.08 * std::sin(7 * a);
    lake.emplace_back(60 + 34 * r * std::cos(a), 40 + 28 * r * std::sin(a));
  }
  std::ostringstream s;
  s << "version: 1\nname: wavy-lake\nworld:\n  bounds: [0, 0, 120, 80]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: " << polygon(lake) << "\n  obstacles: []\n"
    << kTeam
    << "robots:\n  - {name: t1, type: truck, start: [6, 40, 0]}\n  - {name: t2, type: truck, start: [114, 40, "
       "3.14159]}\n"
    << "  - {name: b1, type: boat, start: [60, 40, 0]}\n"
    << "placements:\n  - {template: dock, auto: {count: " << docks << ", between: [land, water]}}\n"
    << "tasks:\n  - {name: p, start: [3, 40], goal: [117, 40], radius: 1.0}\n";
  return s.str();
}

// A river that bends across the world: the payload crosses where it is narrowest to the line.
std::string bend(int docks) {
  std::vector<std::pair<double, double>> left, right;
  for (int i = 0; i <= 40; ++i) {
    const double y = i * 80.0 / 40;
    const double x = 60 + 18 * std::sin(y / 80 * 2 * kPi);
    left.emplace_back(x - 6, y);
    right.emplace_back(x + 6, y);
  }
  std::vector<std::pair<double, double>> river = left;
  for (auto it = right.rbegin(); it != right.rend(); ++it) river.push_back(*it);
  std::ostringstream s;
  s << "version: 1\nname: bend\nworld:\n  bounds: [0, 0, 120, 80]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: " << polygon(river) << "\n  obstacles:\n"
    << "    - polygon: [[25, 30], [32, 30], [32, 50], [25, 50]]\n"
    << kTeam
    << "robots:\n  - {name: t1, type: truck, start: [8, 20, 0]}\n  - {name: t2, type: truck, start: [112, 60, "
       "3.14159]}\n"
    << "  - {name: b1, type: boat, start: [60, 40, 1.5708]}\n"
    << "placements:\n  - {template: dock, auto: {count: " << docks << ", between: [land, water]}}\n"
    << "tasks:\n  - {name: p, start: [5, 20], goal: [115, 60], radius: 1.0}\n";
  return s.str();
}

// An island in a lake: the goal is on the island, so one dock must stand on each shore.
std::string island(int docks) {
  std::vector<std::pair<double, double>> lake, isle;
  for (int i = 0; i < 48; ++i) {
    const double a = i * 2 * kPi / 48;
    lake.emplace_back(60 + 40 * (1 + 0.1 * std::sin(5 * a)) * std::cos(a), 40 + 30 * std::sin(a));
    isle.emplace_back(70 + 12 * (1 + 0.15 * std::cos(3 * a)) * std::cos(-a), 42 + 9 * std::sin(-a));
  }
  std::ostringstream s;
  s << "version: 1\nname: island\nworld:\n  bounds: [0, 0, 120, 80]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: " << polygon(lake) << "\n      holes: [" << polygon(isle)
    << "]\n  obstacles: []\n"
    << kTeam
    << "robots:\n  - {name: t1, type: truck, start: [6, 40, 0]}\n  - {name: t2, type: truck, start: [70, 42, 0]}\n"
    << "  - {name: b1, type: boat, start: [40, 40, 0]}\n"
    << "placements:\n  - {template: dock, auto: {count: " << docks << ", between: [land, water]}}\n"
    << "tasks:\n  - {name: p, start: [3, 40], goal: [74, 42], radius: 1.0}\n";
  return s.str();
}

// A river that meanders across the world from west to east; the payload
// crosses it from south to north where a loop brings the banks close to the line.
std::string meander(int docks, bool by_hand) {
  std::vector<std::pair<double, double>> south, north;
  for (int i = 0; i <= 60; ++i) {
    const double x = i * 2.0;
    const double y = 40 + 14 * std::sin(x / 120 * 3 * kPi);
    const double slope = 14 * 3 * kPi / 120 * std::cos(x / 120 * 3 * kPi);
    const double n = std::sqrt(1 + slope * slope);  // half-width 6 m across the flow
    south.emplace_back(x + 6 * slope / n, y - 6 / n);
    north.emplace_back(x - 6 * slope / n, y + 6 / n);
  }
  for (auto* bank : {&south, &north})
    for (auto& p : *bank) p.first = std::clamp(p.first, 0.0, 120.0);
  std::vector<std::pair<double, double>> river = south;
  for (auto it = north.rbegin(); it != north.rend(); ++it) river.push_back(*it);
  std::ostringstream s;
  s << "version: 1\nname: meander\nworld:\n  bounds: [0, 0, 120, 80]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: " << polygon(river) << "\n  obstacles: []\n"
    << kTeam
    << "robots:\n  - {name: t1, type: truck, start: [60, 5, 1.5708]}\n  - {name: t2, type: truck, start: [60, 75, "
       "-1.5708]}\n"
    << "  - {name: b1, type: boat, start: [20, 54, 0]}\n";
  if (by_hand)  // straight across at x = 60, where the river runs east-west between y = 20 and 32
    s << "placements:\n  - {template: dock, pose: [60, 20, 1.5708]}\n  - {template: dock, pose: [60, 32, "
         "-1.5708]}\n";
  else
    s << "placements:\n  - {template: dock, auto: {count: " << docks << ", between: [land, water]}}\n";
  s << "tasks:\n  - {name: p, start: [60, 3], goal: [60, 77], radius: 1.0}\n";
  return s.str();
}

struct Outcome {
  double planned = 0.0;  // mean planned cost; infinite when a task is not solved
  double seconds = 0.0;  // placing
  long evaluations = 0;
};

double planned_cost(const scenario::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces,
                    std::uint64_t seed) {
  planner::Planner planner(scenario, spaces, seed);
  planner.build();
  const planner::PlanResult r = planner.plan();
  double sum = 0.0;
  for (const auto& t : r.tasks) {
    if (t.status != planner::Status::solved) return std::numeric_limits<double>::infinity();
    sum += t.cost;
  }
  return r.tasks.empty() ? 0.0 : sum / static_cast<double>(r.tasks.size());
}

Outcome place_and_plan(const io::LoadedScenario& loaded, std::uint64_t seed, placement::PlacementSearch how) {
  placement::PlacementOptions options;
  options.search = how;
  const auto report = placement::place_templates(loaded.scenario, loaded.free_spaces, seed, options);
  return {planned_cost(placement::with_placements(loaded.scenario, report), loaded.free_spaces, seed), report.seconds,
          report.evaluations};
}

void compare(const std::string& name, const std::string& text, const std::string* hand) {
  const io::LoadedScenario loaded = io::load_scenario_text(text, name + ".yaml");
  const std::uint64_t seed = run::seed_for(loaded.scenario, std::nullopt);
  const Outcome automatic = place_and_plan(loaded, seed, placement::PlacementSearch::optimise);
  const Outcome best = place_and_plan(loaded, seed, placement::PlacementSearch::dense);
  double random = 0.0;
  constexpr int kRandom = 10;
  int solved = 0;
  for (int i = 0; i < kRandom; ++i) {
    const Outcome r = place_and_plan(loaded, seed + 100 + i, placement::PlacementSearch::random);
    if (std::isfinite(r.planned)) random += r.planned, ++solved;
  }
  double by_hand = std::numeric_limits<double>::quiet_NaN();
  if (hand) {
    const io::LoadedScenario h = io::load_scenario_text(*hand, name + "-hand.yaml");
    by_hand = planned_cost(h.scenario, h.free_spaces, seed);
  }
  std::printf("| %s | %.2f | %.2f | %.2f (%d/%d solved) | %s | %.4f | %ld | %.3f | %ld | %.4f |\n", name.c_str(),
              automatic.planned, best.planned, solved ? random / solved : 0.0, solved, kRandom,
              hand ? (std::to_string(by_hand)).substr(0, std::to_string(by_hand).find('.') + 3).c_str() : "-",
              automatic.seconds, automatic.evaluations, best.seconds, best.evaluations,
              automatic.planned / best.planned);
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const std::string examples = argc > 1 ? argv[1] : "examples";
  std::printf(
      "| world | auto | dense (the limit) | random valid | by hand | auto s | auto evaluations | dense s | "
      "dense evaluations | auto/dense |\n|---|---|---|---|---|---|---|---|---|---|\n");
  const std::string river = read(examples + "/river.yaml");
  const std::string river_auto = read(examples + "/river-auto.yaml");
  compare("river", river_auto, &river);
  const std::string lake = read(examples + "/lake.yaml");
  std::string lake_auto = lake;
  const auto from = lake_auto.find("placements:");
  const auto to = lake_auto.find("\n\n", from);
  lake_auto.replace(from, to - from, "placements:\n  - {template: dock, auto: {count: 2, between: [land, water]}}");
  compare("lake", lake_auto, &lake);
  compare("wavy lake, 1 dock", wavy_lake(1), nullptr);
  compare("wavy lake, 2 docks", wavy_lake(2), nullptr);
  compare("bend, 2 docks", bend(2), nullptr);  // one dock cannot serve a river that splits the land
  compare("island, 2 docks", island(2), nullptr);
  const std::string tips_hand = tips_lake(2, true);
  compare("lake with tips, 2 docks", tips_lake(2, false), &tips_hand);
  const std::string meander_hand = meander(2, true);
  compare("meander, 2 docks", meander(2, false), &meander_hand);

  // Seed by seed against the hand placements: the worst case is what a user meets.
  std::printf("\n| world | auto / by hand, seeds 1-5 | worst | auto s (mean) |\n|---|---|---|---|\n");
  const std::pair<std::string, std::pair<std::string, std::string>> handed[] = {
      {"river", {river_auto, river}},
      {"lake", {lake_auto, lake}},
      {"lake with tips", {tips_lake(2, false), tips_lake(2, true)}},
      {"meander", {meander(2, false), meander(2, true)}},
  };
  for (const auto& [name, texts] : handed) {
    const io::LoadedScenario automatic = io::load_scenario_text(texts.first, name + ".yaml");
    const io::LoadedScenario hand = io::load_scenario_text(texts.second, name + "-hand.yaml");
    std::string ratios;
    double worst = 0.0, seconds = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Outcome a = place_and_plan(automatic, seed, placement::PlacementSearch::optimise);
      const double ratio = a.planned / planned_cost(hand.scenario, hand.free_spaces, seed);
      char cell[16];
      std::snprintf(cell, sizeof cell, "%s%.3f", seed > 1 ? ", " : "", ratio);
      ratios += cell;
      worst = std::max(worst, ratio);
      seconds += a.seconds / 5;
    }
    std::printf("| %s | %s | %.3f | %.3f |\n", name.c_str(), ratios.c_str(), worst, seconds);
  }
  // The real harbour (examples/east-river.yaml): its three piers, and two against the dense search.
  {
    const std::string harbour = read(examples + "/east-river.yaml");
    const io::LoadedScenario loaded = io::load_scenario_text(harbour, "east-river.yaml");
    const auto report = placement::place_templates(loaded.scenario, loaded.free_spaces, 1);
    std::printf(
        "\neast river, 3 piers: placed in %.3f s, planned mean cost %.2f s (%ld plans to judge, %ld polished)\n",
        report.seconds, report.planned, report.confirmed, report.polished);
    std::string two = harbour;
    const auto at = two.find("count: 3");
    two.replace(at, 8, "count: 2");
    compare("east river, 2 piers", two, nullptr);
  }

  std::printf("\n| docks K | auto s | evaluations | estimated mean cost |\n|---|---|---|---|\n");
  for (int docks = 1; docks <= 4; ++docks) {
    const io::LoadedScenario loaded = io::load_scenario_text(wavy_lake(docks), "wavy.yaml");
    const auto report =
        placement::place_templates(loaded.scenario, loaded.free_spaces, run::seed_for(loaded.scenario, std::nullopt));
    std::printf("| %d | %.4f | %ld | %.2f |\n", docks, report.seconds, report.evaluations, report.objective);
  }
  return 0;
}
