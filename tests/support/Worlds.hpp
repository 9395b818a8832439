// Small worlds for geometry tests.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>

namespace itplan::test {

// 100 x 60 land, a river of water at 45 <= x <= 55, one square obstacle 20..25 x 20..30.
inline geometry::World river_world() {
  geometry::World w;
  w.bounds = {0, 0, 100, 60};
  w.default_terrain = "land";
  w.terrain.push_back({"water", {{45, 0}, {55, 0}, {55, 60}, {45, 60}}, {}});
  w.obstacles.push_back({{{20, 20}, {25, 20}, {25, 30}, {20, 30}}});
  return w;
}

inline geometry::AgentType truck() { return {"truck", {"land"}, geometry::BoxFootprint{2.0, 1.0}, 1.5, 1.0}; }
inline geometry::AgentType boat() { return {"boat", {"water"}, geometry::BoxFootprint{3.0, 1.2}, 2.0, 0.5}; }
inline geometry::AgentType buoy(double r) { return {"buoy", {"land"}, geometry::CircleFootprint{r}, 1.0, 1.0}; }

}  // namespace itplan::test
