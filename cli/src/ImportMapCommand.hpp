// `itplan import-map SOURCE --out FILE.yaml [...]` (docs/formats.md section
// 6): a scenario file whose world comes from a GIS vector file or a raster
// (io/MapImport.hpp); the user adds robots, templates and tasks to it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace itplan::cli {

void add_import_map_command(CLI::App& app, std::function<int()>& run);

}  // namespace itplan::cli
