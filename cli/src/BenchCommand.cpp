#include "BenchCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "MethodOptions.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Placing.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/run/BenchRow.hpp>
#include <itplan/run/OmplLog.hpp>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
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

bool declared_by(const planner::MethodInfo& method, const std::string& assignment) {
  return planner::find_param(method, assignment.substr(0, assignment.find('='))) != nullptr;
}

bool declared_by_any(const std::vector<planner::Method>& methods, const std::string& assignment) {
  return std::any_of(methods.begin(), methods.end(),
                     [&](planner::Method m) { return declared_by(planner::method_info(m), assignment); });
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

std::string host_name() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string();
}

std::string iso_utc(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  ::gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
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
  add_method_option(cmd, options->method, "both",
                    "every registered method in turn for each seed (rows one after another, for comparisons "
                    "under the same machine load)");
  add_param_option(cmd, options->params);
  cmd->add_option("--out", options->out, "File to write: the CSV, or with --format ompl OMPL's benchmark log")
      ->required();
  cmd->add_option("--format", options->format,
                  "csv: one row per trial; ompl: OMPL's benchmark log (ompl_benchmark_statistics makes it the "
                  "database Planner Arena compares planners in)")
      ->check(CLI::IsMember({"csv", "ompl"}))
      ->capture_default_str();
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
  std::vector<planner::Method> methods;
  if (options.method == "both")
    for (const planner::MethodInfo& m : planner::registered_methods()) methods.push_back(m.method);
  else
    methods = {planner::find_method(options.method)->method};
  // With several methods, each takes the parameters it declares; one that none declares is refused.
  std::vector<io::LoadedScenario> scenarios;
  for (const planner::Method m : methods) {
    const planner::MethodInfo& info = planner::method_info(m);
    std::vector<std::string> own;
    for (const std::string& p : options.params)
      if (methods.size() == 1 || declared_by(info, p) || !declared_by_any(methods, p)) own.push_back(p);
    std::optional<io::LoadedScenario> changed = with_params(*maybe, info, own);
    if (!changed) return kBadInput;
    scenarios.push_back(std::move(*changed));
  }
  const io::LoadedScenario& loaded = *maybe;
  const std::uint64_t first = run::seed_for(loaded.scenario, options.seed);
  const bool progress = ::isatty(STDERR_FILENO);

  const auto started = std::chrono::system_clock::now();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::vector<Trial>> trials(methods.size());
  std::string csv = std::string(run::bench_csv_header()) + "\n";
  for (int i = 0; i < options.trials; ++i) {
    if (progress) progress_bar(i, options.trials);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      std::optional<Trial> trial = run_trial(scenarios[m], options.scenario, first + static_cast<std::uint64_t>(i),
                                             methods[m], options.time_limit);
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
  if (options.format == "ompl") {
    run::OmplExperiment e;
    e.name = loaded.scenario.name;
    e.version = ITPLAN_VERSION;
    e.host = host_name();
    e.started = iso_utc(started);
    e.setup = "scenario " + options.scenario + "\n";
    e.robots = static_cast<long>(loaded.scenario.robots.size());
    e.tasks = static_cast<long>(loaded.scenario.tasks.size());
    e.seed = first;
    e.time_limit = options.time_limit;
    e.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    e.runs_per_planner = options.trials;
    for (std::size_t m = 0; m < methods.size(); ++m)
      e.planners.push_back({methods[m], scenarios[m].scenario.planner, trials[m]});
    io::write_file_atomically(out, run::ompl_benchmark_log(e));
  } else {
    io::write_file_atomically(out, csv);
  }

  const std::string name = loaded.scenario.name.empty() ? "scenario" : loaded.scenario.name;
  for (std::size_t m = 0; m < methods.size(); ++m)
    print_trials_summary(std::cout, name, planner::to_string(methods[m]), trials[m]);
  std::cout << "wrote " << out.string() << '\n';
  return kSolved;
}

}  // namespace itplan::cli
