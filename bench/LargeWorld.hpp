// The generated large world the benchmarks share.
#pragma once

#include <itplan/geometry/Rng.hpp>
#include <itplan/search/Scenario.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace itplan::bench {

// 500 m x 500 m: a river winding north, 100 rectangular obstacles on land,
// three docks on either bank, three trucks a side and two boats.
inline search::Scenario large_world(long samples) {
  search::Scenario s;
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
  for (int i = 0; i < 3; ++i) {
    s.robots.push_back({"west" + std::to_string(i), "truck", {30.0, 100.0 + 150 * i, 0}});
    s.robots.push_back({"east" + std::to_string(i), "truck", {470.0, 100.0 + 150 * i, std::numbers::pi}});
  }
  for (int i = 0; i < 2; ++i)
    s.robots.push_back({"boat" + std::to_string(i), "boat", {centre(150.0 + 200 * i), 150.0 + 200 * i, std::numbers::pi / 2}});
  geometry::Rng rng(2024);
  while (s.world.obstacles.size() < 100) {
    const double x = rng.uniform(10, 490), y = rng.uniform(10, 490), w = rng.uniform(3, 10), h = rng.uniform(3, 10);
    // Keep the river banks, the task row and the robots' starts clear.
    bool clear = std::abs(x - centre(y)) > half + 25 && std::abs(x + w - centre(y)) > half + 25 && std::abs(y - 250) > 12;
    for (const auto& r : s.robots)
      clear = clear && !(r.start.x > x - 4 && r.start.x < x + w + 4 && r.start.y > y - 4 && r.start.y < y + h + 4);
    if (clear) s.world.obstacles.push_back({{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}});
  }
  s.templates.push_back({"dock", 4.0, {{"truck", {-8, 0, 0}, {-1.8, 0, 0}}, {"boat", {8, 0, std::numbers::pi}, {2.0, 0, std::numbers::pi}}}});
  for (const double y : {100.0, 250.0, 400.0}) {
    const double heading = std::atan2(-slope(y), 1.0);
    s.placements.push_back({"dock", geometry::Pose2{centre(y) - half, y, heading}, std::nullopt});
    s.placements.push_back({"dock", geometry::Pose2{centre(y) + half, y, heading + std::numbers::pi}, std::nullopt});
  }
  s.tasks.push_back({"crate", {20, 250}, {480, 250}, 1.0});
  s.planner.prm.samples = samples;
  return s;
}

}  // namespace itplan::bench
