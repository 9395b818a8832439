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
};

// Inputs larger than this are refused before parsing.
inline constexpr std::size_t kMaxScenarioBytes = 64u << 20;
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
