// Automatic placement measured (issue 7): for the river and lake examples and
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
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/Planner.hpp>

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
constexpr double kPi = std::numbers::pi;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string polygon(const std::vector<std::pair<double, double>>& points) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < points.size(); ++i)
    s << (i ? ", " : "") << "[" << points[i].first << ", " << points[i].second << "]";
  s << "]";
  return s.str();
}

const char* kTeam = R"(agent_types:
  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}
  boat: {terrain: [water], footprint: {box: [3.0, 1.2]}, speed: 2.0}
templates:
  dock:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}
      - {type: boat, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}
planner: {samples: 500, k: 10, template_samples: 60, resolution: 0.1}
)";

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
  constexpr std::uint64_t kSeed = 7;
  const Outcome automatic = place_and_plan(loaded, kSeed, placement::PlacementSearch::optimise);
  const Outcome best = place_and_plan(loaded, kSeed, placement::PlacementSearch::dense);
  double random = 0.0;
  constexpr int kRandom = 10;
  int solved = 0;
  for (int i = 0; i < kRandom; ++i) {
    const Outcome r = place_and_plan(loaded, kSeed + 100 + i, placement::PlacementSearch::random);
    if (std::isfinite(r.planned)) random += r.planned, ++solved;
  }
  double by_hand = std::numeric_limits<double>::quiet_NaN();
  if (hand) {
    const io::LoadedScenario h = io::load_scenario_text(*hand, name + "-hand.yaml");
    by_hand = planned_cost(h.scenario, h.free_spaces, kSeed);
  }
  std::printf("| %s | %.2f | %.2f | %.2f (%d/%d solved) | %s | %.4f | %ld | %.3f | %ld | %.4f |\n", name.c_str(),
              automatic.planned, best.planned, solved ? random / solved : 0.0, solved, kRandom,
              hand ? (std::to_string(by_hand)).substr(0, std::to_string(by_hand).find('.') + 3).c_str() : "-",
              automatic.seconds, automatic.evaluations, best.seconds, best.evaluations,
              automatic.planned / best.planned);
}

}  // namespace

int main(int argc, char** argv) {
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

  std::printf("\n| docks K | auto s | evaluations | estimated mean cost |\n|---|---|---|---|\n");
  for (int docks = 1; docks <= 4; ++docks) {
    const io::LoadedScenario loaded = io::load_scenario_text(wavy_lake(docks), "wavy.yaml");
    const auto report = placement::place_templates(loaded.scenario, loaded.free_spaces, 7);
    std::printf("| %d | %.4f | %ld | %.2f |\n", docks, report.seconds, report.evaluations, report.objective);
  }
  return 0;
}
