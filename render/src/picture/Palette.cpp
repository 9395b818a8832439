#include "Palette.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/render/Picture.hpp>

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

std::string clock_text(double seconds, bool with_seconds) {
  if (!(std::abs(seconds) < 1e15)) return core::number_text(seconds) + " s";  // NaN, infinities: no clock
  const double unit = with_seconds ? 1 : 60;
  const double whole = std::round(std::abs(seconds) / unit) * unit;
  const auto two = [](int v) { return (v < 10 ? "0" : "") + std::to_string(v); };
  std::string out = (seconds < 0 && whole > 0 ? "-" : "") + std::to_string(static_cast<long long>(whole / 3600)) + ":" +
                    two(static_cast<int>(std::fmod(whole, 3600) / 60));
  if (with_seconds) out += ":" + two(static_cast<int>(std::fmod(whole, 60)));
  return out;
}

std::string time_text(double seconds) {
  return std::abs(seconds) < 3600 ? core::number_text(seconds) + " s" : clock_text(seconds);
}

double nice_time_step(double about) {
  if (!(about > 0) || !std::isfinite(about)) return 1.0;
  if (about < 45) return nice_step(about);
  for (const double m : {60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0, 7200.0, 10800.0, 21600.0, 43200.0})
    if (m >= about * 0.7) return m;
  return 86400 * std::max(1.0, std::round(about / 86400));
}

}  // namespace itplan::render::picture

namespace itplan::render {

std::string terrain_colour_hex(const scenario::Scenario& scenario, const std::string& kind) {
  const auto kinds = scenario.world.kinds();
  const auto at = std::find(kinds.begin(), kinds.end(), kind) - kinds.begin();
  return picture::terrain_colour(kind, static_cast<std::size_t>(at)).hex();
}
std::string type_colour_hex(std::size_t type) { return picture::type_colour(type).hex(); }
std::string task_colour_hex(std::size_t task) { return picture::task_colour(task).hex(); }
std::string task_letter(std::size_t task) { return picture::task_letter(task); }
std::string handoff_colour_hex() { return picture::kHandoff.hex(); }
std::string obstacle_colour_hex() { return picture::kObstacle.hex(); }

}  // namespace itplan::render
