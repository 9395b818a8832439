#include "GeorefCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/maps/Georef.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace itplan::cli {
namespace {

// "X,Y" or "X Y", two finite numbers; none for anything else.
std::optional<geometry::Point2> point_of(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '\t') c = ' ';
  std::istringstream in(text);
  std::string a, b, rest;
  if (!(in >> a >> b) || (in >> rest)) return std::nullopt;
  const auto x = core::parse_number(a), y = core::parse_number(b);
  if (!x || !y) return std::nullopt;
  return geometry::Point2(*x, *y);
}

// Degrees to about a tenth of a millimetre, metres to the millimetre.
std::string coordinate_text(double v, maps::Frame frame) {
  return core::fixed_text(v, frame == maps::Frame::wgs84 ? 9 : 3);
}

}  // namespace

void add_georef_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<GeorefOptions>();
  CLI::App* cmd = app.add_subcommand(
      "georef", "Convert points between a mapped world's frames: wgs84 (longitude, latitude), map (its CRS), local");
  cmd->add_option("SCENARIO", options->scenario, "Scenario or world file with world.georef (import-map writes it)")
      ->required();
  const auto frames = CLI::IsMember({"wgs84", "map", "local"});
  cmd->add_option("--from", options->from,
                  "Frame of the points given: wgs84 (longitude latitude in degrees), map (the CRS's coordinates, a "
                  "ROS map's frame), local (the world's metres); default wgs84")
      ->check(frames);
  cmd->add_option("--to", options->to, "Frame of the points written; default local")->check(frames);
  cmd->add_option("POINT", options->points,
                  "Points as X,Y (after -- when X is negative); none: read 'X Y' lines from standard input");
  cmd->callback([options, &run] { run = [options] { return run_georef(*options, std::cin); }; });
}

int run_georef(const GeorefOptions& options, std::istream& in) {
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario, {.world_only = true});
  if (!maybe) return kBadInput;
  const auto from = *maps::frame_from_string(options.from), to = *maps::frame_from_string(options.to);
  std::vector<geometry::Point2> points;
  const auto take = [&](const std::string& text, const std::string& where) {
    const auto p = point_of(text);
    if (!p) std::cerr << "itplan georef: " << where << ": expected a point X,Y or 'X Y', found '" << text << "'\n";
    if (p) points.push_back(*p);
    return p.has_value();
  };
  for (std::size_t i = 0; i < options.points.size(); ++i)
    if (!take(options.points[i], "POINT " + std::to_string(i + 1))) return kBadInput;
  if (options.points.empty()) {
    int number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos || line.front() == '#') continue;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!take(line, "standard input, line " + std::to_string(number))) return kBadInput;
    }
  }
  try {
    for (const auto& p : maps::convert_points(maybe->scenario.world.georef, from, to, points))
      std::cout << coordinate_text(p.x(), to) << ' ' << coordinate_text(p.y(), to) << '\n';
  } catch (const maps::GeorefError& e) {
    std::cerr << options.scenario << ": " << e.what() << '\n';
    return kBadInput;
  }
  return kSolved;
}

}  // namespace itplan::cli
