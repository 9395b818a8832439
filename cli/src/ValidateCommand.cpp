#include "ValidateCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "Summary.hpp"

#include <itplan/io/ScenarioLoader.hpp>

#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <memory>

namespace itplan::cli {

void add_validate_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Load and check a scenario; print a summary and every problem");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_flag("--strict", options->strict, "Treat warnings (unknown keys, ...) as errors");
  cmd->callback([options, &run] { run = [options] { return run_validate(*options); }; });
}

int run_validate(const ValidateOptions& options) {
  try {
    const auto start = std::chrono::steady_clock::now();
    const io::LoadedScenario loaded = io::load_scenario_file(options.scenario, {options.strict});
    spdlog::info("loaded and checked {} in {:.1f} ms", options.scenario,
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    for (const auto& w : loaded.warnings) std::cerr << w.str() << '\n';
    print_summary(std::cout, options.scenario, loaded);
    return kSolved;
  } catch (const io::InputError& e) {
    return report_bad_input(e, options.scenario);
  }
}

}  // namespace itplan::cli
