#include "ExecuteCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "FaultOptions.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Placing.hpp"
#include "PlanFile.hpp"

#include <itplan/Error.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/run/Execute.hpp>
#include <itplan/run/SimulationUnderFaults.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace itplan::cli {
namespace {

const std::vector<std::string>& execute_output_names() {
  static const std::vector<std::string> names{"plan.json", "faults.csv", "summary.json"};
  return names;
}

}  // namespace

void add_execute_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ExecuteOptions>();
  CLI::App* cmd = app.add_subcommand(
      "execute",
      "Execute a plan by its execution graph while robots are late, break down or find a dock closed; write "
      "DIR/plan.json (the executed history), faults.csv and summary.json");
  cmd->add_option("PLAN", options->plan, "plan.json written by 'itplan plan'")->required();
  cmd->add_option("--scenario", options->scenario, "The scenario it is a plan of")->required();
  cmd->add_option("--out", options->out, "Output folder (created if missing)")->required();
  add_fault_options(cmd, options->faults);
  cmd->add_option("--seed", options->seed, "Seed of the delays (default: the plan's seed)")->check(seed_check());
  cmd->add_option("--time-limit", options->time_limit,
                  "Seconds for the whole run; what it cuts short is not delivered (exit 4)")
      ->check(seconds_check());
  cmd->callback([options, &run] { run = [options] { return run_execute(*options); }; });
}

int run_execute(const ExecuteOptions& options) {
  const std::filesystem::path out(options.out);
  if (const auto problem = folder_problem(out)) return refuse_output("--out", *problem);
  std::optional<io::LoadedScenario> loaded = load_or_report(options.scenario);
  if (!loaded) return kBadInput;
  const scenario::Scenario& s = loaded->scenario;
  const std::optional<std::string> plan = read_plan_file(options.plan);
  if (!plan) return kBadInput;
  std::optional<io::PlanRecord> record;
  try {
    record = io::read_plan_record(s, *plan, options.plan);
  } catch (const io::InputError& e) {
    return report_bad_input(e, options.plan);
  }
  const std::optional<execution::Faults> faults = faults_of(options.faults, s, record->placements.size());
  if (!faults) return kBadInput;
  if (const auto problem = remove_outputs(out, execute_output_names())) return refuse_output("--out", *problem);
  std::vector<std::filesystem::path> outputs;
  for (const auto& name : execute_output_names()) outputs.push_back(out / name);
  remove_partials_on_signal(outputs);

  run::ExecuteRequest request;
  request.faults = *faults;
  request.policy = options.faults.policy;
  request.seed = options.seed.value_or(record->seed.value_or(1));
  if (options.time_limit) request.stop = core::StopCondition::after(*options.time_limit);
  run::ExecutedPlan executed;
  if (request.policy == "replan") {
    // The session that replans needs the roadmaps: built as `itplan plan` builds them, with the plan's seed.
    run::RunOptions run_options;
    run_options.seed = record->seed.value_or(run::kDefaultSeed);
    run_options.stop = request.stop;
    int status = kSolved;
    std::optional<run::RunResult> built = build_or_report(*loaded, run_options, status);
    if (!built) return status;
    if (!built->planner || built->built != planner::Status::solved) {
      std::cerr << options.scenario << ": the time limit ran out before the roadmaps were built\n";
      return kTimeout;
    }
    executed = run::execute_replanning(*built->planner, *record, built->seed, request);
  } else {
    executed = run::execute_plan(s, *plan, *record, request);
  }

  std::filesystem::create_directories(out);
  io::write_file_atomically(out / "plan.json", executed.plan_json);
  io::write_file_atomically(out / "faults.csv", executed.faults_csv);
  io::write_file_atomically(out / "summary.json", executed.summary_json);
  std::cout << executed.summary_text;
  std::cout << "wrote " << (out / "plan.json").string() << ", faults.csv, summary.json\n";
  for (const auto& why : executed.undelivered) std::cerr << options.plan << ": " << why << '\n';
  // Never in a plan itplan writes; a plan edited or made elsewhere may
  // have robots meeting as planned, which no order of its steps keeps apart.
  if (const long conflicts = executed.graph.stats.plan_conflicts; conflicts > 0)
    std::cerr << options.plan << ": warning: the schedule itself has " << conflicts << " conflict"
              << (conflicts == 1 ? "" : "s")
              << " (robots closer than their footprints allow at one time, as planned), which executing by its "
                 "dependencies cannot keep apart (execution.stats.plan_conflicts)\n";
  if (executed.run.summary.cut_short) {
    std::cerr << options.plan << ": the time limit ran out before the execution ended\n";
    return kTimeout;
  }
  return executed.undelivered.empty() ? kSolved : kInfeasible;
}

}  // namespace itplan::cli
