#include "BenchCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Placing.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/planner/PlanQuery.hpp>
#include <itplan/planner/Planner.hpp>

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

constexpr const char* kColumns =
    "seed,method,solved,preprocessing_s,planning_s,makespan,cost,motion_queries,handoffs,"
    "task_planning_s,schedule_s,graph_searches,edge_checks,status";

struct Trial {
  std::uint64_t seed = 0;
  planner::Status status = planner::Status::solved;
  double preprocessing_s = 0, planning_s = 0, task_planning_s = 0, schedule_s = 0;
  double makespan = 0, cost = 0;
  long motion_queries = 0, handoffs = 0, graph_searches = 0, edge_checks = 0;
  bool solved() const { return status == planner::Status::solved; }
};

// One trial; nothing when a template cannot be built with its seed (reported as bad input).
std::optional<Trial> run_trial(const io::LoadedScenario& loaded, const std::string& file, std::uint64_t seed,
                               planner::Method method, const std::optional<double>& time_limit) {
  const geometry::StopCondition stop =
      time_limit ? geometry::StopCondition::after(*time_limit) : geometry::StopCondition();
  // Automatic placements are resolved for each trial's seed, as `plan` would; that time is pre-processing.
  scenario::Scenario scenario = loaded.scenario;
  double placing_s = 0.0;
  if (placement::has_automatic_placements(scenario)) {
    const Placed placed = place_or_report(loaded, file, seed, {}, stop);
    if (placed.status == kBadInput) return std::nullopt;
    if (!placed.report) {
      Trial failed;
      failed.seed = seed;
      failed.status = placed.status == kTimeout ? planner::Status::timeout : planner::Status::infeasible;
      return failed;
    }
    scenario = placement::with_placements(std::move(scenario), *placed.report);
    placing_s = placed.report->seconds;
  }
  planner::Planner planner(std::move(scenario), loaded.free_spaces, seed);
  const std::optional<planner::Status> built = build_or_report(planner, loaded, stop);
  if (!built) return std::nullopt;
  const planner::PlanResult r = planner::plan_or_unplanned(planner, *built, {.method = method, .stop = stop});
  Trial t;
  t.seed = seed;
  t.status = r.status;
  const auto& st = r.stats;
  t.preprocessing_s = placing_s + st.templates_s + st.roadmaps_s;
  t.task_planning_s = st.search_s + st.auction_s + st.smoothing_s;
  t.schedule_s = st.schedule_s;
  t.planning_s = t.task_planning_s + t.schedule_s;
  t.makespan = r.schedule.makespan;
  for (const auto& task : r.tasks) {
    t.cost += task.cost;
    for (const auto& s : task.subtasks) t.handoffs += s.handoff.has_value();
  }
  t.motion_queries = st.motion_queries;
  t.graph_searches = st.lazy_searches;
  t.edge_checks = st.edge_checks;
  return t;
}

std::string row(const Trial& t, const char* method) {
  char line[512];
  // Makespan and cost describe a plan: empty when some task was not planned.
  char makespan[32] = "", cost[32] = "";
  if (t.solved()) {
    std::snprintf(makespan, sizeof makespan, "%.6f", t.makespan);
    std::snprintf(cost, sizeof cost, "%.6f", t.cost);
  }
  std::snprintf(line, sizeof line, "%llu,%s,%d,%.6f,%.6f,%s,%s,%ld,%ld,%.6f,%.6f,%ld,%ld,%s\n",
                static_cast<unsigned long long>(t.seed), method, t.solved() ? 1 : 0, t.preprocessing_s, t.planning_s,
                makespan, cost, t.motion_queries, t.handoffs, t.task_planning_s, t.schedule_s, t.graph_searches,
                t.edge_checks, planner::to_string(t.status));
  return line;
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

void print_summary(std::ostream& out, const std::string& name, const char* method, const std::vector<Trial>& trials) {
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
      ->check(CLI::IsMember({"it", "tmp", "both"}))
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
    methods = {planner::Method::it, planner::Method::tmp};
  else
    methods = {*planner::method_from_string(options.method)};
  const std::uint64_t first = options.seed.value_or(loaded.scenario.seed.value_or(1));
  const bool progress = ::isatty(STDERR_FILENO);

  std::vector<std::vector<Trial>> trials(methods.size());
  std::string csv = std::string(kColumns) + "\n";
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
      csv += row(trials[m].back(), planner::to_string(methods[m]));
    }
  }
  if (progress) progress_bar(options.trials, options.trials), std::cerr << '\n';

  const std::filesystem::path out(options.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  io::write_file_atomically(out, csv);

  const std::string name = loaded.scenario.name.empty() ? "scenario" : loaded.scenario.name;
  for (std::size_t m = 0; m < methods.size(); ++m)
    print_summary(std::cout, name, planner::to_string(methods[m]), trials[m]);
  std::cout << "wrote " << out.string() << '\n';
  return kSolved;
}

}  // namespace itplan::cli
