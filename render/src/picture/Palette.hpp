// Colours shared by the map and the timeline: io/Palette.hpp's, as Rgb.
#pragma once

#include "Canvas.hpp"

#include <itplan/io/Palette.hpp>

#include <string>

namespace itplan::render::picture {

// Terrain kinds by name where the name says it (water is blue), else by index.
Rgb terrain_colour(const std::string& kind, std::size_t index);
// Agent types by index: strong colours that stand out on every terrain colour.
Rgb type_colour(std::size_t index);

// Tasks by index: the payload's line on the map, its events on the timeline.
// How many task colours there are before they repeat.
inline constexpr std::size_t kTaskColours = io::kTaskColours;
Rgb task_colour(std::size_t index);
// Tasks by index as letters: A to Z, then AA, AB, ... (hand-offs are A1, A2, B1, ...).
std::string task_letter(std::size_t index);

inline const Rgb kInk = rgb(0x222222);
inline const Rgb kObstacle = rgb(0x5b5b5b);
inline const Rgb kProblem = rgb(0xe31a1c);
inline const Rgb kHandoff = rgb(0xffb000);

// A round length for a scale or an axis: 1, 2 or 5 times a power of ten, near `about`.
double nice_step(double about);
std::string length_text(double metres);
// A time on a clock: "1:51:23", or "1:51" with `seconds` false.
std::string clock_text(double seconds, bool with_seconds = true);
// Times as people read them, as the viewer shows them: "42.5 s" under an
// hour, "1:51:23" from one on.
std::string time_text(double seconds);
// A round step for a time axis: 1, 2 or 5 times a power of ten under a
// minute, then 1, 2, 5, 10, 15, 30 minutes, then 1, 2, 3, 6, 12 hours and
// whole days, near `about` seconds.
double nice_time_step(double about);

}  // namespace itplan::render::picture
