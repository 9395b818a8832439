#include <itplan/io/Palette.hpp>

#include <algorithm>
#include <cctype>

namespace itplan::io {

TerrainClass terrain_class(const std::string& kind) {
  std::string k;
  for (const char c : kind) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto has = [&](const char* word) { return k.find(word) != std::string::npos; };
  if (has("water") || has("lake") || has("river") || has("sea") || has("ocean")) return TerrainClass::water;
  if (has("land") || has("ground") || has("field")) return TerrainClass::land;
  if (has("grass") || has("forest") || has("park")) return TerrainClass::green;
  if (has("sand") || has("beach")) return TerrainClass::sand;
  if (has("road") || has("asphalt") || has("street")) return TerrainClass::road;
  if (has("mud") || has("swamp") || has("marsh")) return TerrainClass::mud;
  return TerrainClass::other;
}

unsigned terrain_hex(const std::string& kind, std::size_t index) {
  switch (terrain_class(kind)) {
    case TerrainClass::water:
      return 0x9ecae1;
    case TerrainClass::land:
      return 0xf1e9d2;
    case TerrainClass::green:
      return 0xc7e6a3;
    case TerrainClass::sand:
      return 0xf6dd9b;
    case TerrainClass::road:
      return 0xd4d4d4;
    case TerrainClass::mud:
      return 0xc4b49a;
    case TerrainClass::other:
      break;
  }
  static const unsigned others[] = {0xe5d8f0, 0xfde0c5, 0xd0ece7, 0xf9d5e5, 0xe8e8c0};
  return others[index % 5];
}

unsigned terrain_hex(const geometry::World& world, const std::string& kind) {
  const auto kinds = world.kinds();
  return terrain_hex(kind, static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin()));
}

unsigned type_hex(std::size_t index) {
  static const unsigned colours[] = {0xd95f02, 0x1d3f8f, 0x1b9e77, 0x7570b3, 0xe7298a, 0x66a61e, 0xa6761d};
  return colours[index % 7];
}

unsigned task_hex(std::size_t index) {
  // Apart from the type colours, which outline the lines; sixteen before
  // they repeat (the letters tell tasks apart beyond).
  static const unsigned colours[kTaskColours] = {0x7b2cbf, 0xe7298a, 0x00a6a6, 0x9c6b00, 0x6a994e, 0xc1121f,
                                                 0x4361ee, 0x5f0f40, 0xf77f00, 0x264653, 0x8d99ae, 0xff99c8,
                                                 0x80ed99, 0x3a0ca3, 0xe9c46a, 0x55dde0};
  return colours[index % kTaskColours];
}

}  // namespace itplan::io
