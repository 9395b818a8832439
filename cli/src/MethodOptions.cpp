#include "MethodOptions.hpp"

#include "ExitStatus.hpp"

#include <itplan/Error.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <iostream>

namespace itplan::cli {

CLI::Option* add_method_option(CLI::App* cmd, std::string& method, const std::string& extra,
                               const std::string& extra_help) {
  std::vector<std::string> names;
  std::string help;
  for (const planner::MethodInfo& m : planner::registered_methods()) {
    names.push_back(m.name);
    for (const std::string& alias : m.aliases) names.push_back(alias);
    help += (help.empty() ? "" : "; ") + m.name + ": " + m.summary;
  }
  if (!extra.empty()) {
    names.push_back(extra);
    help += "; " + extra + ": " + extra_help;
  }
  return cmd->add_option("--method", method, help + " (itplan methods lists them)")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
}

CLI::Option* add_param_option(CLI::App* cmd, std::vector<std::string>& params) {
  return cmd
      ->add_option("--param", params,
                   "NAME=VALUE: a parameter of the method instead of the scenario's planner.NAME (repeatable; "
                   "itplan methods lists them)")
      ->allow_extra_args(false);  // one value each time, so a scenario after it stays the scenario
}

std::optional<io::LoadedScenario> with_params(const io::LoadedScenario& loaded, const planner::MethodInfo& method,
                                              const std::vector<std::string>& params) {
  io::LoadedScenario changed = loaded;
  try {
    for (const std::string& p : params) planner::set_param(method, changed.scenario.planner, p);
  } catch (const UsageError& e) {
    std::cerr << "itplan: --param: " << e.what() << '\n';
    return std::nullopt;
  }
  // The limits between parameters (samples x k, steps per edge) as the loader applies them.
  for (const scenario::Problem& problem : scenario::check_scenario(changed.scenario).problems)
    if (problem.severity == scenario::Severity::error && problem.path.rfind("planner.", 0) == 0) {
      std::cerr << "itplan: --param: " << problem.path << ": " << problem.message << '\n';
      return std::nullopt;
    }
  return changed;
}

namespace {

int list_methods() {
  for (const planner::MethodInfo& m : planner::registered_methods()) {
    std::cout << m.name;
    for (const std::string& alias : m.aliases) std::cout << " (also " << alias << ")";
    std::cout << ": " << m.summary << "\n";
    const scenario::PlannerSettings defaults;
    for (const planner::MethodParam& p : m.params)
      std::cout << "  " << p.name << " (" << p.kind << ", " << p.range << ", default " << p.get(defaults)
                << "): " << p.description << "\n";
  }
  return kSolved;
}

}  // namespace

void add_methods_command(CLI::App& app, std::function<int()>& run) {
  CLI::App* cmd =
      app.add_subcommand("methods", "List the planning methods and the parameters each takes (--method, --param)");
  cmd->callback([&run] { run = [] { return list_methods(); }; });
}

}  // namespace itplan::cli
