#include "PlaceCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Placing.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/run/Run.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace itplan::cli {

void add_place_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<PlaceOptions>();
  CLI::App* cmd = app.add_subcommand("place", "Resolve automatic placements; write the scenario with their poses");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_option("--out", options->out, "Scenario file to write")->required();
  cmd->add_option("--seed", options->seed, "Seed (default: the scenario's seed, else 1)")->check(seed_check());
  cmd->add_option("--sampled-tasks", options->sampled_tasks,
                  "Place for this many seeded random task pairs instead of the scenario's tasks")
      ->check(CLI::Range(1L, 10000L));
  cmd->add_option("--time-limit", options->time_limit, "Seconds for placing and the confirming plan together")
      ->check(seconds_check());
  cmd->callback([options, &run] { run = [options] { return run_place(*options); }; });
}

int run_place(const PlaceOptions& options) {
  if (const auto problem = file_problem(options.out, {})) return refuse_output("--out", *problem);
  remove_partials_on_signal({options.out});
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario);
  if (!maybe) return kBadInput;
  const io::LoadedScenario& loaded = *maybe;
  const std::uint64_t seed = run::seed_for(loaded.scenario, options.seed);
  const core::StopCondition stop =
      options.time_limit ? core::StopCondition::after(*options.time_limit) : core::StopCondition();
  placement::PlacementOptions settings;
  settings.sampled_tasks = options.sampled_tasks;
  const Placed placed = place_or_report(loaded, options.scenario, seed, settings, stop);
  if (!placed.report) return placed.status;
  const placement::PlacementReport& report = *placed.report;
  const scenario::Scenario resolved = placement::with_placements(loaded.scenario, report);

  const std::filesystem::path out(options.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  io::write_file_atomically(out, io::scenario_yaml(resolved));

  char line[256];
  const std::string name = resolved.name.empty() ? "scenario" : resolved.name;
  std::cout << name << ": placed " << report.placements.size() << " placement(s)\n";
  for (std::size_t i = 0; i < report.placements.size(); ++i) {
    const auto& p = report.placements[i];
    std::snprintf(line, sizeof line, "  %zu. %s at (%.2f, %.2f), heading %.3f\n", i, p.template_name.c_str(), p.pose->x,
                  p.pose->y, p.pose->theta);
    std::cout << line;
  }
  std::snprintf(line, sizeof line,
                "estimated mean cost %.2f s (greedy start %.2f s) over %s; %ld evaluations, %ld of %ld places fit "
                "along %.1f m of shoreline; %.3f s%s\n",
                report.objective, report.greedy_objective,
                options.sampled_tasks ? (std::to_string(options.sampled_tasks) + " sampled task pairs").c_str()
                                      : "the scenario's tasks",
                report.evaluations, report.valid_stations, report.stations, report.shoreline_length, report.seconds,
                report.fallback ? " (NLopt failed: kept the best point seen)" : "");
  std::cout << line;

  // Confirm by planning for real, as `plan` would plan the file written.
  if (!resolved.tasks.empty()) {
    io::LoadedScenario placed_scenario = loaded;  // the same text, so errors keep their lines
    placed_scenario.scenario = resolved;
    planner::PlanResult r;
    try {
      r = run::run_scenario(placed_scenario, {.seed = seed, .stop = stop}).result;
    } catch (const io::InputError& e) {  // a template that cannot be built
      print_diagnostics(e);
      return kBadInput;
    }
    double total = 0.0;
    int solved = 0;
    for (const auto& t : r.tasks)
      if (t.status == planner::Status::solved) total += t.cost, ++solved;
    std::snprintf(line, sizeof line, "planned: %d of %zu task(s) solved, mean cost %.2f s\n", solved, r.tasks.size(),
                  solved ? total / solved : 0.0);
    std::cout << line;
  }
  std::cout << "wrote " << out.string() << '\n';
  return kSolved;
}

}  // namespace itplan::cli
