// Map sources written by the map tests: binary PGM images, and what a world
// imported from one holds at a point.
#pragma once

#include "support/Command.hpp"

#include <itplan/geometry/PolygonCheck.hpp>
#include <itplan/geometry/World.hpp>

#include <fstream>
#include <string>

namespace itplan::test {

// A binary PGM (P5) of width x height cells, value(column, row) with row 0 at the top.
template <class Value>
std::string pgm(const std::string& name, int width, int height, Value value) {
  std::string text = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  for (int row = 0; row < height; ++row)
    for (int column = 0; column < width; ++column) text += static_cast<char>(value(column, row));
  const fs::path p = temp_path(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

inline bool in_obstacle(const geometry::World& w, const geometry::Point2& p) {
  for (const auto& o : w.obstacles)
    if (geometry::polygon_contains(o.polygon, p)) return true;
  return false;
}

}  // namespace itplan::test
