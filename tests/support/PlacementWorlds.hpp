// Worlds that automatic placement is measured on (bench/placement.cpp) and
// tested on (tests/placement): one definition each, so that the benchmark's
// case and the test's are the same world.
#pragma once

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace itplan::bench {

inline std::string polygon(const std::vector<std::pair<double, double>>& points) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < points.size(); ++i)
    s << (i ? ", " : "") << "[" << points[i].first << ", " << points[i].second << "]";
  s << "]";
  return s.str();
}

// Trucks on land, boats on the water, a dock between them; the planner settings.
inline constexpr const char* kTeam = R"(agent_types:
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

// A lake with four sharp tips (a star); the payload goes from beyond the west
// tip to beyond the east one. The best docks stand in the tips facing along
// the lake, where no shore normal points.
inline std::string tips_lake(int docks, bool by_hand) {
  std::vector<std::pair<double, double>> lake;
  for (int i = 0; i < 8; ++i) {
    const double a = i * std::numbers::pi / 4;
    const double r = i % 2 == 0 ? (i % 4 == 0 ? 45.0 : 30.0) : 25.0;
    lake.emplace_back(60 + r * std::cos(a), 40 + r * std::sin(a));
  }
  std::ostringstream s;
  s << "version: 1\nname: tips-lake\nworld:\n  bounds: [0, 0, 120, 80]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: " << polygon(lake) << "\n  obstacles: []\n"
    << kTeam
    << "robots:\n  - {name: t1, type: truck, start: [4, 40, 0]}\n  - {name: t2, type: truck, start: [116, 40, "
       "3.14159]}\n"
    << "  - {name: b1, type: boat, start: [60, 40, 0]}\n";
  if (by_hand)
    s << "placements:\n  - {template: dock, pose: [15.7, 40, 0]}\n  - {template: dock, pose: [104.3, 40, 3.14159]}\n";
  else
    s << "placements:\n  - {template: dock, auto: {count: " << docks << ", between: [land, water]}}\n";
  s << "tasks:\n  - {name: p, start: [2, 40], goal: [118, 40], radius: 1.0}\n";
  return s.str();
}

}  // namespace itplan::bench
