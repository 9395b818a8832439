// The colours every output draws with, as 0xRRGGBB: the pictures, the
// viewer and the ROS bag's markers, so a lake is the same blue in plan.svg,
// in the browser and in Foxglove, and task C the same colour in all three.
#pragma once

#include <itplan/geometry/World.hpp>

#include <cstddef>
#include <string>

namespace itplan::io {

// What a terrain kind's name says it is (case aside): "lake", "river",
// "sea", "ocean" and "water" are water, and so on; other names are other.
enum class TerrainClass { water, land, green, sand, road, mud, other };
TerrainClass terrain_class(const std::string& kind);

// A terrain kind's fill: by its class, or for other kinds by its index among
// the world's kinds.
unsigned terrain_hex(const std::string& kind, std::size_t index);
// The same for a kind of `world`, its index that among world.kinds().
unsigned terrain_hex(const geometry::World& world, const std::string& kind);
// Agent types by index: strong colours that stand out on every terrain colour.
unsigned type_hex(std::size_t index);
// Tasks by index: the payload's line and marker, its events on the timeline;
// kTaskColours of them before they repeat.
inline constexpr std::size_t kTaskColours = 16;
unsigned task_hex(std::size_t index);

}  // namespace itplan::io
