#include "BenchCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Placing.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/run/BenchRow.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace itplan::cli {
namespace {

using Trial = run::BenchRow;

// One trial; nothing when a template cannot be built with its seed (reported as bad input).
std::optional<Trial> run_trial(const io::LoadedScenario& loaded, const std::string& file, std::uint64_t seed,
                               planner::Method method, const std::optional<double>& time_limit) {
  run::RunOptions options{.seed = seed, .method = method};
  if (time_limit) options.stop = core::StopCondition::after(*time_limit);
  try {
    const run::RunResult r = run::run_scenario(loaded, options);
    if (!r.planner) report_placement_timeout(file);
    return run::bench_row(r, method);
  } catch (const placement::PlacementError& e) {
    report_placement_error(loaded, e);
    return run::unplaceable_row(seed, method);
  } catch (const io::InputError& e) {  // a template that cannot be built with this seed
    print_diagnostics(e);
    return std::nullopt;
  }
}

std::string row(const Trial& t) {
  std::string line;
  for (const auto& field : run::bench_csv_fields(t)) line += (line.empty() ? "" : ",") + field;
  return line + "\n";
}

// Mean and sample standard deviation of one figure over the solved trials.
template <class F>
std::string mean_sd(const std::vector<Trial>& trials, F figure, const char* format) {
  double n = 0, sum = 0, squares = 0;
  for (const auto& t : trials) {
    if (!t.solved()) continue;
    const double v = figure(t);
    n += 1;
    sum += v;
    squares += v * v;
  }
  if (n == 0) return "-";
  const double mean = sum / n;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (squares - n * mean * mean) / (n - 1))) : 0.0;
  char text[96];
  std::snprintf(text, sizeof text, format, mean, sd);
  return text;
}

void print_trials_summary(std::ostream& out, const std::string& name, const char* method,
                          const std::vector<Trial>& trials) {
  int solved = 0;
  for (const auto& t : trials) solved += t.solved();
  out << name << ", method " << method << ": " << solved << '/' << trials.size()
      << " trials solved (mean +- sd over the solved)\n"
      << "  preprocessing "
      << mean_sd(
             trials, [](const Trial& t) { return t.preprocessing_s; }, "%.4f +- %.4f s")
      << ", task planning "
      << mean_sd(
             trials, [](const Trial& t) { return t.task_planning_s; }, "%.4f +- %.4f s")
      << ", schedule "
      << mean_sd(
             trials, [](const Trial& t) { return t.schedule_s; }, "%.4f +- %.4f s")
      << '\n'
      << "  makespan "
      << mean_sd(
             trials, [](const Trial& t) { return t.makespan; }, "%.2f +- %.2f s")
      << ", cost "
      << mean_sd(
             trials, [](const Trial& t) { return t.cost; }, "%.2f +- %.2f s")
      << ", motion queries "
      << mean_sd(
             trials, [](const Trial& t) { return static_cast<double>(t.motion_queries); }, "%.1f +- %.1f")
      << ", hand-offs "
      << mean_sd(
             trials, [](const Trial& t) { return static_cast<double>(t.handoffs); }, "%.2f +- %.2f")
      << '\n';
}

void progress_bar(int done, int total) {
  constexpr int kWidth = 30;
  const int filled = total == 0 ? kWidth : done * kWidth / total;
  std::cerr << "\ritplan bench: [" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done
            << '/' << total << " trials" << std::flush;
}

}  // namespace

void add_bench_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Repeated trials, each with its own seed; one CSV row per trial");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_option("--trials", options->trials, "Number of trials")->required()->check(CLI::Range(1, 100000));
  cmd->add_option("--method", options->method,
                  "it: Interaction Templates; tmp: the FFRob-style baseline; both: it then tmp for each seed "
                  "(two rows a seed, for comparisons under the same machine load)")
      ->check(CLI::IsMember({"it", "tmp", "ffrob", "both"}))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "CSV file to write")->required();
  cmd->add_option("--seed", options->seed,
                  "Seed of the first trial; the next ones count up (default: the "
                  "scenario's seed, else 1)")
      ->check(seed_check());
  cmd->add_option("--time-limit", options->time_limit, "Seconds per trial for building and planning together")
      ->check(seconds_check());
  cmd->callback([options, &run] { run = [options] { return run_bench(*options); }; });
}

int run_bench(const BenchOptions& options) {
  if (const auto problem = file_problem(options.out, {})) return refuse_output("--out", *problem);
  remove_partials_on_signal({options.out});
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario);
  if (!maybe) return kBadInput;
  const io::LoadedScenario& loaded = *maybe;
  std::vector<planner::Method> methods;
  if (options.method == "both")
    methods = {planner::Method::it, planner::Method::ffrob};
  else
    methods = {*planner::method_from_string(options.method)};
  const std::uint64_t first = run::seed_for(loaded.scenario, options.seed);
  const bool progress = ::isatty(STDERR_FILENO);

  std::vector<std::vector<Trial>> trials(methods.size());
  std::string csv = std::string(run::bench_csv_header()) + "\n";
  for (int i = 0; i < options.trials; ++i) {
    if (progress) progress_bar(i, options.trials);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      std::optional<Trial> trial =
          run_trial(loaded, options.scenario, first + static_cast<std::uint64_t>(i), methods[m], options.time_limit);
      if (!trial) {
        if (progress) std::cerr << '\n';
        return kBadInput;  // before anything is written
      }
      trials[m].push_back(*trial);
      csv += row(trials[m].back());
    }
  }
  if (progress) progress_bar(options.trials, options.trials), std::cerr << '\n';

  const std::filesystem::path out(options.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  io::write_file_atomically(out, csv);

  const std::string name = loaded.scenario.name.empty() ? "scenario" : loaded.scenario.name;
  for (std::size_t m = 0; m < methods.size(); ++m)
    print_trials_summary(std::cout, name, planner::to_string(methods[m]), trials[m]);
  std::cout << "wrote " << out.string() << '\n';
  return kSolved;
}

}  // namespace itplan::cli
