// The generated large world the benchmarks share.
#pragma once

#include <itplan/core/Rng.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace itplan::bench {

// How large a generated world is, beyond its samples.
struct LargeWorldSize {
  int trucks_per_bank = 3;
  int boats = 2;
  int tasks = 1;
  int docks_per_bank = 3;
};

// 500 m x 500 m: a river winding north, 100 rectangular obstacles on land,
// docks on either bank, trucks on both banks and boats on the river; the
// tasks carry crates along the row y = 250 from the west bank to the east.
inline scenario::Scenario large_world(long samples, const LargeWorldSize& size = {}) {
  scenario::Scenario s;
  s.name = "large";
  s.world.bounds = {0, 0, 500, 500};
  s.world.default_terrain = "land";
  auto centre = [](double y) { return 250 + 40 * std::sin(y / 60); };
  auto slope = [](double y) { return 40.0 / 60 * std::cos(y / 60); };
  const double half = 10;
  geometry::Polygon river;
  for (double y = 0; y <= 500; y += 10) river.emplace_back(centre(y) - half, y);
  for (double y = 500; y >= 0; y -= 10) river.emplace_back(centre(y) + half, y);
  s.world.terrain.push_back({"water", river, {}});
  s.agent_types.push_back({"truck", {"land"}, geometry::BoxFootprint{2, 1}, 1.5, 1.0});
  s.agent_types.push_back({"boat", {"water"}, geometry::BoxFootprint{3, 1.2}, 2.0, 1.0});
  // Spread over the height, keeping the defaults of the first version (3 a bank at 100, 250, 400).
  auto spread = [](int i, int n, double lo, double hi) {
    return n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (n - 1);
  };
  for (int i = 0; i < size.trucks_per_bank; ++i) {
    const double y = spread(i, size.trucks_per_bank, 100, 400);
    s.robots.push_back({"west" + std::to_string(i), "truck", {30.0, y, 0}});
    s.robots.push_back({"east" + std::to_string(i), "truck", {470.0, y, std::numbers::pi}});
  }
  for (int i = 0; i < size.boats; ++i) {
    const double y = spread(i, size.boats, 150, 350);
    s.robots.push_back({"boat" + std::to_string(i), "boat", {centre(y), y, std::numbers::pi / 2}});
  }
  core::Rng rng(2024);
  while (s.world.obstacles.size() < 100) {
    const double x = rng.uniform(10, 490), y = rng.uniform(10, 490), w = rng.uniform(3, 10), h = rng.uniform(3, 10);
    // Keep the river banks, the task row and the robots' starts clear.
    bool clear =
        std::abs(x - centre(y)) > half + 25 && std::abs(x + w - centre(y)) > half + 25 && std::abs(y - 250) > 12;
    for (const auto& r : s.robots)
      clear = clear && !(r.start.x > x - 4 && r.start.x < x + w + 4 && r.start.y > y - 4 && r.start.y < y + h + 4);
    if (clear) s.world.obstacles.push_back({{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}});
  }
  s.templates.push_back(
      {"dock",
       4.0,
       {{"truck", {-8, 0, 0}, {-1.8, 0, 0}}, {"boat", {8, 0, std::numbers::pi}, {2.0, 0, std::numbers::pi}}}});
  for (int i = 0; i < size.docks_per_bank; ++i) {
    const double y = spread(i, size.docks_per_bank, 100, 400);
    const double heading = std::atan2(-slope(y), 1.0);
    s.placements.push_back({"dock", geometry::Pose2{centre(y) - half, y, heading}, std::nullopt});
    s.placements.push_back({"dock", geometry::Pose2{centre(y) + half, y, heading + std::numbers::pi}, std::nullopt});
  }
  for (int i = 0; i < size.tasks; ++i)
    s.tasks.push_back({"crate" + std::to_string(i), {20.0 + 4 * i, 250}, {480.0 - 4 * i, 250}, 1.0});
  s.planner.prm.samples = samples;
  return s;
}

}  // namespace itplan::bench
