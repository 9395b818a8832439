#include "SimulateCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "FaultOptions.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Pictures.hpp"
#include "Placing.hpp"

#include <itplan/io/Arrivals.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/run/Run.hpp>
#include <itplan/run/Simulation.hpp>
#include <itplan/run/SimulationUnderFaults.hpp>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace itplan::cli {
namespace {

const std::vector<std::string>& simulate_output_names() {
  static const std::vector<std::string> names{"plan.json",    "tasks.jsonl", "arrivals.csv",
                                              "summary.json", "plan.html",   "faults.csv"};
  return names;
}

// Whole numbers, however long: a line is never cut.
void print_summary(const run::SimulationSummary& s) {
  std::cout << fmt::format("delivered {} of {} payloads in {:.2f} s: {:.1f} an hour\n", s.delivered, s.payloads,
                           s.span_s, s.throughput_per_hour);
  const std::string offline = s.offline_computed
                                  ? fmt::format("offline, all known at 0: mean {:.2f} s; online/offline {:.3f}",
                                                s.offline_mean_service_s, s.service_ratio)
                                  : std::string("offline reference not computed: the time limit ran out");
  std::cout << fmt::format("service time over the {} delivered: mean {:.2f} s, p95 {:.2f} s ({})\n", s.delivered,
                           s.mean_service_s, s.p95_service_s, offline);
  std::cout << fmt::format("replanning: {} times, p50 {:.1f} ms, p99 {:.1f} ms\n", s.replannings, s.p50_replan_s * 1e3,
                           s.p99_replan_s * 1e3);
}

}  // namespace

void add_simulate_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Reveal payloads at their release times to the planner while the fleet works; write DIR/plan.json "
      "(the executed history), tasks.jsonl, arrivals.csv and summary.json");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_option("--out", options->out, "Output folder (created if missing)")->required();
  auto* arrivals = cmd->add_option("--arrivals", options->arrivals,
                                   "Tasks from FILE.jsonl, one JSON object a line, releases in order "
                                   "(default: the scenario's tasks, each at its release)");
  auto* rate = cmd->add_option("--rate", options->rate, "A seeded Poisson stream: payloads per minute")
                   ->check(seconds_check().description("a positive number"))
                   ->excludes(arrivals);
  auto* payloads = cmd->add_option("--payloads", options->payloads, "How many payloads the --rate stream brings")
                       ->check(CLI::Range(1, 1000000));
  rate->needs(payloads);
  payloads->needs(rate);
  cmd->add_option("--seed", options->seed, "Seed (default: the scenario's seed, else 1)")->check(seed_check());
  cmd->add_option("--window", options->window,
                  "Replan once per this many seconds, gathering the releases in it (default: at each release)")
      ->check(window_check());
  cmd->add_option("--time-limit", options->time_limit,
                  "Seconds for the whole run; what it cuts short is not delivered (exit 1)")
      ->check(seconds_check());
  cmd->add_flag("--html", options->html, "Also write DIR/plan.html, the viewer of the history");
  // The session plans knowing nothing of them; its history is then executed under them.
  add_fault_options(cmd, options->faults);
  cmd->callback([options, &run] { run = [options] { return run_simulate(*options); }; });
}

int run_simulate(const SimulateOptions& options) {
  const std::filesystem::path out(options.out);
  if (const auto problem = folder_problem(out)) return refuse_output("--out", *problem);
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario);
  if (!maybe) return kBadInput;
  const io::LoadedScenario& loaded = *maybe;
  std::vector<scenario::Task> tasks = loaded.scenario.tasks;
  if (!options.arrivals.empty()) {
    try {
      tasks = io::read_arrivals_file(options.arrivals, loaded.scenario);
    } catch (const io::InputError& e) {
      return report_bad_input(e, options.arrivals);
    }
  }
  if (const auto problem = remove_outputs(out, simulate_output_names())) return refuse_output("--out", *problem);
  std::vector<std::filesystem::path> outputs;
  for (const auto& name : simulate_output_names()) outputs.push_back(out / name);
  remove_partials_on_signal(outputs);

  run::RunOptions run_options;
  run_options.seed = options.seed;
  if (options.time_limit) run_options.stop = core::StopCondition::after(*options.time_limit);
  int status = kSolved;
  std::optional<run::RunResult> maybe_built = build_or_report(loaded, run_options, status);
  if (!maybe_built) return status;
  run::RunResult& built = *maybe_built;
  if (!built.planner || built.built != planner::Status::solved) {
    std::cerr << options.scenario << ": the time limit ran out before the roadmaps were built\n";
    return kTimeout;
  }
  planner::Planner& planner = *built.planner;
  std::optional<execution::Faults> faults;
  if (options.faults.any()) {
    faults = faults_of(options.faults, planner.scenario(), planner.scenario().placements.size());
    if (!faults) return kBadInput;
  }
  if (options.rate) tasks = run::poisson_stream(planner, *options.rate, *options.payloads, built.seed);
  if (tasks.empty()) {
    std::cerr << options.scenario << ": no payloads to simulate (give the scenario tasks, --arrivals or --rate)\n";
    return kBadInput;
  }
  // Policy replan: the session is told of breakdowns and closures as they happen.
  const bool replan = faults && options.faults.policy == "replan";
  const run::Simulation sim = run::simulate(
      planner, tasks, {.window = options.window, .stop = run_options.stop, .told = replan ? &*faults : nullptr});
  for (const auto& w : sim.history.warnings) spdlog::warn("{}", w);

  // The history's tasks are the stream's: files and pictures name them.
  scenario::Scenario s = planner.scenario();
  s.tasks = sim.tasks;
  std::string plan_text = io::plan_json(s, sim.history, built.seed);
  std::vector<run::ArrivalRow> rows = sim.rows;
  run::SimulationSummary summary = sim.summary;
  std::string summary_text = run::summary_json(summary);
  std::optional<run::SimulationUnderFaults> executed;
  if (faults) {
    run::ExecuteRequest request;
    request.faults = *faults;
    request.policy = options.faults.policy;
    request.seed = built.seed;
    request.stop = run_options.stop;
    executed = run::execute_simulation(s, sim, plan_text, request);
    plan_text = executed->executed.plan_json;
    rows = executed->rows;
    summary = executed->summary;
    summary_text = executed->summary_json;
  }
  std::filesystem::create_directories(out);
  io::write_file_atomically(out / "plan.json", plan_text);
  io::write_file_atomically(out / "tasks.jsonl", io::arrivals_jsonl(sim.tasks));
  io::write_file_atomically(out / "arrivals.csv", run::arrivals_csv(rows));
  io::write_file_atomically(out / "summary.json", summary_text);
  std::string wrote = (out / "plan.json").string() + ", tasks.jsonl, arrivals.csv, summary.json";
  if (executed) {
    io::write_file_atomically(out / "faults.csv", executed->executed.faults_csv);
    wrote += ", faults.csv";
  }
  if (options.html) {
    planner::PlanResult drawn = sim.history;  // what happened: under faults, the executed schedule
    if (executed) drawn.schedule = executed->executed.run.executed;
    const render::PlanDrawing drawing = render::drawing_of(s, drawn);
    io::write_file_atomically(out / "plan.html",
                              render::plan_html(s, drawing, plan_text, (out / "plan.json").string(), {}));
    wrote += ", plan.html";
  }
  print_summary(summary);
  if (executed) std::cout << executed->executed.summary_text;
  std::cout << "wrote " << wrote << '\n';
  // Each payload not delivered, the first ten by name (a stream cut short leaves thousands).
  std::vector<std::string> missed;
  for (const auto& row : rows)
    if (row.delivered < 0) missed.push_back(row.task + " (" + row.status + ")");
  for (std::size_t i = 0; i < missed.size() && i < 10; ++i)
    std::cerr << options.scenario << ": payload " << missed[i] << " was not delivered\n";
  if (missed.size() > 10)
    std::cerr << options.scenario << ": and " << missed.size() - 10
              << " more payloads were not delivered (arrivals.csv)\n";
  return summary.delivered == summary.payloads ? kSolved : kInfeasible;
}

}  // namespace itplan::cli
