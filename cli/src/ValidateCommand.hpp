// `itplan validate SCENARIO [--strict] [--render FILE]`: load, check,
// summarise, list problems; draw the scenario with its problems in red.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace itplan::cli {

struct ValidateOptions {
  std::string scenario;
  bool strict = false;
  std::string render;  // picture to draw, problems in red; empty: none
};

// Registers the subcommand; `run` is set to what it does when chosen.
void add_validate_command(CLI::App& app, std::function<int()>& run);

int run_validate(const ValidateOptions& options);

}  // namespace itplan::cli
