#include "Palette.hpp"

#include <itplan/core/Numbers.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace itplan::render::picture {

Rgb terrain_colour(const std::string& kind, std::size_t index) {
  std::string k;
  for (const char c : kind) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto has = [&](const char* word) { return k.find(word) != std::string::npos; };
  if (has("water") || has("lake") || has("river") || has("sea") || has("ocean")) return rgb(0x9ecae1);
  if (has("land") || has("ground") || has("field")) return rgb(0xf1e9d2);
  if (has("grass") || has("forest") || has("park")) return rgb(0xc7e6a3);
  if (has("sand") || has("beach")) return rgb(0xf6dd9b);
  if (has("road") || has("asphalt") || has("street")) return rgb(0xd4d4d4);
  if (has("mud") || has("swamp") || has("marsh")) return rgb(0xc4b49a);
  static const unsigned others[] = {0xe5d8f0, 0xfde0c5, 0xd0ece7, 0xf9d5e5, 0xe8e8c0};
  return rgb(others[index % 5]);
}

Rgb type_colour(std::size_t index) {
  static const unsigned colours[] = {0xd95f02, 0x1d3f8f, 0x1b9e77, 0x7570b3, 0xe7298a, 0x66a61e, 0xa6761d};
  return rgb(colours[index % 7]);
}

Rgb task_colour(std::size_t index) {
  // Apart from the type colours, which outline the lines; sixteen before
  // they repeat (the letters tell tasks apart beyond).
  static const unsigned colours[] = {0x7b2cbf, 0xe7298a, 0x00a6a6, 0x9c6b00, 0x6a994e, 0xc1121f, 0x4361ee, 0x5f0f40,
                                     0xf77f00, 0x264653, 0x8d99ae, 0xff99c8, 0x80ed99, 0x3a0ca3, 0xe9c46a, 0x55dde0};
  return rgb(colours[index % kTaskColours]);
}

std::string task_letter(std::size_t index) {
  std::string out;
  for (std::size_t i = index + 1; i > 0; i = (i - 1) / 26)
    out.insert(out.begin(), static_cast<char>('A' + (i - 1) % 26));
  return out;
}

double nice_step(double about) {
  if (!(about > 0) || !std::isfinite(about)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(about)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= about * 0.7) return m * power;
  return 10 * power;
}

std::string length_text(double metres) {
  return metres >= 1000 ? core::number_text(metres / 1000) + " km" : core::number_text(metres) + " m";
}

}  // namespace itplan::render::picture
