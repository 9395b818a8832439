// A generated archipelago for fleets: square islands of 60 m in a
// grid with 20 m channels, a warehouse on each island, a dock on each
// island's four sides, three trucks in four on the islands, boats in the
// channels, and payloads between random islands. Shared by the scale
// benchmark and the fleet tests.
#pragma once

#include <itplan/core/Rng.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace itplan::bench {

struct FleetSize {
  int robots = 100;
  int payloads = 20;
  // Roadmap samples per agent type and island; 0 for the default 400.
  long samples_per_island = 0;
  std::uint64_t layout_seed = 15;  // where trucks, boats and payloads go
};

inline constexpr double kIsland = 60.0;
inline constexpr double kChannel = 20.0;

inline scenario::Scenario fleet_world(const FleetSize& size) {
  const int trucks = static_cast<int>(std::lround(0.75 * size.robots));
  const int boats = size.robots - trucks;
  const int islands = std::max(2, (trucks + 4) / 5);
  const int cols = static_cast<int>(std::ceil(std::sqrt(islands * 5.0 / 3.0)));
  const int rows = (islands + cols - 1) / cols;
  const double pitch = kIsland + kChannel;

  scenario::Scenario s;
  s.name = "fleet" + std::to_string(size.robots) + "x" + std::to_string(size.payloads);
  s.seed = 7;
  s.world.bounds = {0, 0, kChannel + cols * pitch, kChannel + rows * pitch};
  s.world.default_terrain = "water";
  s.agent_types.push_back({"truck", {"land"}, geometry::BoxFootprint{2, 1}, 1.5, 1.0});
  s.agent_types.push_back({"boat", {"water"}, geometry::BoxFootprint{3, 1.2}, 2.0, 1.0});
  s.templates.push_back(
      {"dock",
       4.0,
       {{"truck", {-8, 0, 0}, {-1.8, 0, 0}}, {"boat", {8, 0, std::numbers::pi}, {2.0, 0, std::numbers::pi}}}});

  struct Centre {
    double x, y;
  };
  std::vector<Centre> centres;
  for (int i = 0; i < islands; ++i) {
    const double x0 = kChannel + (i % cols) * pitch, y0 = kChannel + (i / cols) * pitch;
    const double x1 = x0 + kIsland, y1 = y0 + kIsland;
    s.world.terrain.push_back({"land", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
    const double cx = x0 + kIsland / 2, cy = y0 + kIsland / 2;
    centres.push_back({cx, cy});
    s.world.obstacles.push_back({{{cx - 8, cy - 8}, {cx + 8, cy - 8}, {cx + 8, cy + 8}, {cx - 8, cy + 8}}});
    // Facing from land into water on each side.
    s.placements.push_back({"dock", geometry::Pose2{x1, cy, 0}, std::nullopt});
    s.placements.push_back({"dock", geometry::Pose2{cx, y1, std::numbers::pi / 2}, std::nullopt});
    s.placements.push_back({"dock", geometry::Pose2{x0, cy, std::numbers::pi}, std::nullopt});
    s.placements.push_back({"dock", geometry::Pose2{cx, y0, -std::numbers::pi / 2}, std::nullopt});
  }

  // Truck stands: the corners of the yard round the warehouse, then beside
  // the dock lanes; island after island.
  const double stands[][2] = {{-20, -20}, {20, 20}, {-20, 20}, {20, -20}, {-20, -8},
                              {20, 8},    {8, -20}, {-8, 20},  {-8, -20}, {8, 20}};
  for (int t = 0; t < trucks; ++t) {
    const Centre& c = centres[t % islands];
    const auto* d = stands[(t / islands) % 10];
    s.robots.push_back({"truck" + std::to_string(t), "truck", {c.x + d[0], c.y + d[1], 0}});
  }
  // Boat moorings: channel crossings, then the middles of the channels
  // between them (away from the docks at the islands' side middles).
  std::vector<geometry::Pose2> moorings;
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= cols; ++c) moorings.push_back({kChannel / 2 + c * pitch, kChannel / 2 + r * pitch, 0});
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c < cols; ++c) {
      moorings.push_back({kChannel + c * pitch + 12, kChannel / 2 + r * pitch, 0});
      moorings.push_back({kChannel + c * pitch + kIsland - 12, kChannel / 2 + r * pitch, 0});
    }
  for (int b = 0; b < boats && b < static_cast<int>(moorings.size()); ++b)
    s.robots.push_back({"boat" + std::to_string(b), "boat", moorings[b]});

  // Payloads from a yard spot on one island to one on another.
  core::Rng rng(size.layout_seed);
  const auto spot = [&](const Centre& c) {
    for (;;) {
      const double x = rng.uniform(-24, 24), y = rng.uniform(-24, 24);
      if (std::max(std::abs(x), std::abs(y)) < 12) continue;  // the warehouse and its apron
      if (std::abs(y) < 3 || std::abs(x) < 3) continue;       // the dock lanes
      bool clear = true;
      for (const auto& robot : s.robots)
        clear = clear && std::hypot(robot.start.x - (c.x + x), robot.start.y - (c.y + y)) > 4;
      if (clear) return geometry::Point2(c.x + x, c.y + y);
    }
  };
  for (int p = 0; p < size.payloads; ++p) {
    const int from = static_cast<int>(rng.below(islands));
    int to = static_cast<int>(rng.below(islands - 1));
    if (to >= from) ++to;
    s.tasks.push_back({"payload" + std::to_string(p), spot(centres[from]), spot(centres[to]), 1.5});
  }
  s.planner.prm.samples = (size.samples_per_island > 0 ? size.samples_per_island : 400) * islands;
  return s;
}

}  // namespace itplan::bench
