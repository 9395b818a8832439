#include <itplan/io/Palette.hpp>

#include <algorithm>
#include <cctype>
#include <vector>

namespace itplan::io {

namespace {

// Each class with the words that name it and its fill: one row each, so a
// class's name and its colour cannot drift apart.
struct ClassRow {
  TerrainClass terrain;
  std::vector<const char*> words;
  unsigned hex;
};
const std::vector<ClassRow>& class_rows() {
  static const std::vector<ClassRow> rows = {
      {TerrainClass::water, {"water", "lake", "river", "sea", "ocean"}, 0x9ecae1},
      {TerrainClass::land, {"land", "ground", "field"}, 0xf1e9d2},
      {TerrainClass::green, {"grass", "forest", "park"}, 0xc7e6a3},
      {TerrainClass::sand, {"sand", "beach"}, 0xf6dd9b},
      {TerrainClass::road, {"road", "asphalt", "street"}, 0xd4d4d4},
      {TerrainClass::mud, {"mud", "swamp", "marsh"}, 0xc4b49a},
  };
  return rows;
}

}  // namespace

TerrainClass terrain_class(const std::string& kind) {
  std::string k;
  for (const char c : kind) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const ClassRow& row : class_rows())
    for (const char* word : row.words)
      if (k.find(word) != std::string::npos) return row.terrain;
  return TerrainClass::other;
}

unsigned terrain_hex(const std::string& kind, std::size_t index) {
  const TerrainClass terrain = terrain_class(kind);
  for (const ClassRow& row : class_rows())
    if (row.terrain == terrain) return row.hex;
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
