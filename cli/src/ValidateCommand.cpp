#include "ValidateCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "Outputs.hpp"
#include "Pictures.hpp"
#include "Summary.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/ScenarioTemplates.hpp>
#include <itplan/run/Run.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <tuple>

namespace itplan::cli {

void add_validate_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Load and check a scenario; print a summary and every problem");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_flag("--strict", options->strict, "Treat warnings (unknown keys, ...) as errors");
  cmd->add_option("--render", options->render,
                  "Also draw the scenario to FILE.svg or FILE.png, each problem marked in red where it is");
  cmd->callback([options, &run] { run = [options] { return run_validate(*options); }; });
}

namespace {

// The scenario with every problem that has a place marked there, and listed.
void draw(const std::string& file, const scenario::Scenario& scenario, const std::vector<io::Diagnostic>& problems) {
  render::PlanDrawing drawing;
  for (const auto& d : problems) {
    const std::string where = std::to_string(d.line) + ":" + std::to_string(d.column) + ": ";
    drawing.problems.push_back({render::place_of(scenario, d.path), where + d.message});
  }
  write_map(file, scenario, drawing, {});
  std::cout << "wrote " << file << '\n';
}

// Builds every template as `plan` would with the scenario's seed (Alg. 1 in
// an empty world): one that cannot be built is an error at its participant.
std::vector<io::Diagnostic> template_problems(const io::LoadedScenario& loaded) {
  std::vector<io::Diagnostic> problems;
  const std::uint64_t seed = run::seed_for(loaded.scenario, std::nullopt);
  for (std::size_t i = 0; i < loaded.scenario.templates.size(); ++i) {
    try {
      planner::build_scenario_template(loaded.scenario, i, seed);
    } catch (const templates::TemplateError& e) {
      problems.push_back(io::template_diagnostic(loaded, e));
    }
  }
  return problems;
}

}  // namespace

int run_validate(const ValidateOptions& options) {
  if (!options.render.empty()) {
    if (const auto problem = file_problem(options.render, {".svg", ".png"})) return refuse_output("--render", *problem);
    remove_partials_on_signal({options.render});
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const io::LoadedScenario loaded = io::load_scenario_file(options.scenario, {options.strict});
    spdlog::info("loaded and checked {} in {:.1f} ms", options.scenario,
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (std::vector<io::Diagnostic> problems = template_problems(loaded); !problems.empty()) {
      problems.insert(problems.begin(), loaded.warnings.begin(), loaded.warnings.end());
      std::stable_sort(problems.begin(), problems.end(), [](const io::Diagnostic& a, const io::Diagnostic& b) {
        return std::tie(a.line, a.column) < std::tie(b.line, b.column);
      });
      throw io::InputError(std::move(problems), std::make_shared<const scenario::Scenario>(loaded.scenario));
    }
    for (const auto& w : loaded.warnings) std::cerr << w.str() << '\n';
    print_scenario_summary(std::cout, options.scenario, loaded);
    if (!options.render.empty()) draw(options.render, loaded.scenario, loaded.warnings);
    return kSolved;
  } catch (const io::InputError& e) {
    const int status = report_bad_input(e, options.scenario);
    if (!options.render.empty()) {
      if (e.partial() && e.partial()->world.bounds.width() > 0 && e.partial()->world.bounds.height() > 0)
        draw(options.render, *e.partial(), e.diagnostics());
      else
        std::cerr << options.render << ": not drawn: the scenario's world could not be read\n";
    }
    return status;
  }
}

}  // namespace itplan::cli
