// `itplan georef SCENARIO [--from F] [--to F] [X,Y ...]`: points between a
// georeferenced world's frames (maps/Georef.hpp): longitude and latitude,
// the map's CRS, the world's own metres. Points from the arguments, else
// from standard input, one "X Y" (or "X,Y") a line; one "X Y" a line out.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace itplan::cli {

struct GeorefOptions {
  std::string scenario;
  std::string from = "wgs84";
  std::string to = "local";
  std::vector<std::string> points;
};

void add_georef_command(CLI::App& app, std::function<int()>& run);
int run_georef(const GeorefOptions& options, std::istream& in);

}  // namespace itplan::cli
