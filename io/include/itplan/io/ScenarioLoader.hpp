// Loads a version-1 scenario (docs/formats.md section 1) into plain model types,
// reporting every problem with its file, line, column and key path.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/io/Diagnostic.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace itplan::io {

struct LoadOptions {
  bool strict = false;  // warnings (unknown keys, ...) become errors
  // A file without `agent_types` and `robots` (a world alone, as `itplan
  // import-map` writes one) loads with none, to be drawn (`itplan render`).
  bool world_only = false;
};

// Scenarios larger than this are refused before parsing. Loading is linear
// in the size; a MiB costs up to about 5 s and 280 MB on this project's
// 2-core machines (many small obstacles, whose union CGAL computes exactly),
// about 1 s and 130 MB for robots or tasks (bench/load_scaling.py). 4 MiB
// holds 50,000 obstacles, 75,000 robots or a 100,000-point shoreline and
// loads within about 20 s and 1.2 GB.
inline constexpr std::size_t kMaxScenarioBytes = 4u << 20;
// What a scenario file that does not exist is reported as (Python raises
// FileNotFoundError for it).
inline constexpr const char* kNoSuchFile = "cannot read the file: no such file";
// plan.json files read back (`itplan render --plan`) larger than this are refused.
inline constexpr std::size_t kMaxPlanBytes = 256u << 20;
// Mappings and sequences nested deeper than this are refused.
inline constexpr int kMaxNesting = 64;

struct LoadedScenario {
  scenario::Scenario scenario;
  std::vector<Diagnostic> warnings;
  std::vector<geometry::FreeSpace> free_spaces;  // one per agent type, scenario order
  SourceMap source;                              // where each key path is in the file
};

// Throws InputError when the scenario is rejected.
LoadedScenario load_scenario_file(const std::filesystem::path& file, const LoadOptions& options = {});

// `file_name` is what the messages call the text.
LoadedScenario load_scenario_text(std::string_view text, const std::string& file_name, const LoadOptions& options = {});

}  // namespace itplan::io
