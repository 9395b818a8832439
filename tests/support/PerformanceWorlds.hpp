// The worlds and robots the performance benchmarks share: a 100 m x 100 m
// field of land with a lake (terrain a land robot must keep off) and N
// rotated rectangular obstacles, from open (N = 10) to cluttered (N = 400).
#pragma once

#include <itplan/core/Rng.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/World.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace itplan::bench {

inline geometry::World performance_world(int obstacles, std::uint64_t seed = 2026) {
  geometry::World w;
  w.bounds = {0, 0, 100, 100};
  w.default_terrain = "land";
  geometry::Polygon lake;
  for (int i = 0; i < 8; ++i) {
    const double a = 2 * std::numbers::pi * i / 8;
    lake.emplace_back(70 + 12 * std::cos(a), 30 + 12 * std::sin(a));
  }
  w.terrain.push_back({"water", lake, {}});
  core::Rng rng(seed);
  // Smaller obstacles when there are many; centres far enough apart that no
  // two overlap (obstacles stay separate simple polygons).
  const double largest = obstacles <= 50 ? 2.0 : 1.0;
  const double apart = 2 * std::sqrt(2.0) * largest + 0.1;
  for (int attempt = 0; static_cast<int>(w.obstacles.size()) < obstacles && attempt < 1000000; ++attempt) {
    const double cx = rng.uniform(2, 98), cy = rng.uniform(2, 98);
    const double hl = rng.uniform(0.4, largest), hw = rng.uniform(0.4, largest), a = rng.uniform(0, std::numbers::pi);
    if (std::hypot(cx - 70, cy - 30) < 14 + largest * 1.5) continue;  // keep the lake's shore open
    bool clear = true;
    for (const auto& o : w.obstacles) {
      double ox = 0, oy = 0;
      for (const auto& p : o.polygon) ox += p.x() / 4, oy += p.y() / 4;
      clear = clear && std::hypot(ox - cx, oy - cy) > apart;
    }
    if (!clear) continue;
    geometry::Polygon p;
    for (const auto& [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const double x = sx * hl, y = sy * hw;
      p.emplace_back(cx + x * std::cos(a) - y * std::sin(a), cy + x * std::sin(a) + y * std::cos(a));
    }
    w.obstacles.push_back({p});
  }
  return w;
}

// A point robot (a 5 cm disc: itplan's footprints have a size) and a 2 m x 1 m box.
// The point robot turns at 1000 rad/s: it has no heading to turn, so turning
// must not cost time (itplan poses always carry one; durations count turning).
inline geometry::AgentType point_robot() { return {"point", {"land"}, geometry::CircleFootprint{0.05}, 1.0, 1000.0}; }
inline geometry::AgentType box_robot() { return {"box", {"land"}, geometry::BoxFootprint{2.0, 1.0}, 1.0, 1.0}; }

}  // namespace itplan::bench
