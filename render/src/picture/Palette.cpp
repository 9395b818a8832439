#include "Palette.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/io/Palette.hpp>
#include <itplan/render/Picture.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::render::picture {

Rgb terrain_colour(const std::string& kind, std::size_t index) { return rgb(io::terrain_hex(kind, index)); }

Rgb type_colour(std::size_t index) { return rgb(io::type_hex(index)); }

Rgb task_colour(std::size_t index) { return rgb(io::task_hex(index)); }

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
  return picture::rgb(io::terrain_hex(scenario.world, kind)).hex();
}
std::string type_colour_hex(std::size_t type) { return picture::type_colour(type).hex(); }
std::string task_colour_hex(std::size_t task) { return picture::task_colour(task).hex(); }
std::string task_letter(std::size_t task) { return picture::task_letter(task); }
std::string handoff_colour_hex() { return picture::kHandoff.hex(); }
std::string obstacle_colour_hex() { return picture::kObstacle.hex(); }

}  // namespace itplan::render
