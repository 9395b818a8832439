// `--method NAME` and `--param NAME=VALUE` as the method registry
// (planner/Methods.hpp) declares them, for `plan` and `bench`; and
// `itplan methods`, which lists what is registered.
#pragma once

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Methods.hpp>

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace itplan::cli {

// `extra`: another name the option takes (bench's "both"), with what it means.
CLI::Option* add_method_option(CLI::App* cmd, std::string& method, const std::string& extra = {},
                               const std::string& extra_help = {});
CLI::Option* add_param_option(CLI::App* cmd, std::vector<std::string>& params);

// The scenario with `params` applied as `method` declares them, checked as a
// loaded scenario is; nothing, after printing why, when one is refused.
std::optional<io::LoadedScenario> with_params(const io::LoadedScenario& loaded, const planner::MethodInfo& method,
                                              const std::vector<std::string>& params);

void add_methods_command(CLI::App& app, std::function<int()>& run);

}  // namespace itplan::cli
