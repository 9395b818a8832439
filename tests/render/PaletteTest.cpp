// One palette for every output (io/Palette.hpp): what the pictures and the
// viewer fill a terrain kind with is what the ROS bag outlines it with, and
// a kind's name decides its class whatever its case.
#include <itplan/io/Palette.hpp>
#include <itplan/render/Picture.hpp>

#include "support/Planning.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

namespace itplan::test {
namespace {

std::string hex(unsigned rgb) {
  char text[8];
  std::snprintf(text, sizeof text, "#%06x", rgb);
  return text;
}

TEST(Palette, WaterByAnyOfItsNamesIsOneBlue) {
  for (const char* kind : {"water", "Lake", "river", "North Sea", "ocean", "harbour_water"})
    EXPECT_EQ(io::terrain_class(kind), io::TerrainClass::water) << kind;
  EXPECT_EQ(io::terrain_class("land"), io::TerrainClass::land);
  EXPECT_EQ(io::terrain_class("Asphalt road"), io::TerrainClass::road);
  EXPECT_EQ(io::terrain_class("quay"), io::TerrainClass::other);
  EXPECT_EQ(io::terrain_hex("lake", 0), io::terrain_hex("river", 3));
  // Kinds the names do not place differ from one another by their index.
  EXPECT_NE(io::terrain_hex("quay", 0), io::terrain_hex("pier", 1));
}

TEST(Palette, ThePicturesUseTheSharedColours) {
  const io::LoadedScenario loaded = io::load_scenario_text(example("lake"), "lake.yaml");
  const geometry::World& world = loaded.scenario.world;
  std::set<std::string> fills;
  for (const std::string& kind : world.kinds()) {
    EXPECT_EQ(render::terrain_colour_hex(loaded.scenario, kind), hex(io::terrain_hex(world, kind))) << kind;
    fills.insert(render::terrain_colour_hex(loaded.scenario, kind));
  }
  EXPECT_EQ(fills.size(), world.kinds().size());  // each kind its own colour
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(render::task_colour_hex(k), hex(io::task_hex(k))) << k;
    EXPECT_EQ(render::type_colour_hex(k), hex(io::type_hex(k))) << k;
  }
  EXPECT_NE(io::task_hex(7), io::task_hex(8));  // sixteen before they repeat (the bag once had eight)
  EXPECT_EQ(io::task_hex(0), io::task_hex(io::kTaskColours));
}

}  // namespace
}  // namespace itplan::test
