#include "PlanCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "MethodOptions.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "Pictures.hpp"
#include "Placing.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/run/Execute.hpp>
#include <itplan/run/Export.hpp>
#include <itplan/run/Run.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

namespace itplan::cli {
namespace {

// `placing_s`: the automatic placement's seconds, none without `auto:` placements.
void print_plan_summary(std::ostream& out, const scenario::Scenario& s, const planner::PlanResult& r,
                        std::uint64_t seed, std::optional<double> placing_s) {
  char line[512];
  out << (s.name.empty() ? "scenario" : s.name) << ": " << planner::to_string(r.status) << " (seed " << seed
      << (r.method == planner::Method::ffrob ? ", task-and-motion baseline" : "") << ")\n";
  for (const auto& t : r.tasks) {
    const auto& task = r.queried[t.task];
    if (t.status != planner::Status::solved) {
      // Why, once: on stderr, where the command says what went wrong.
      out << "task " << task.name << ": " << planner::to_string(t.status) << " (why: on stderr)\n";
      continue;
    }
    std::size_t handoffs = 0;
    for (const auto& sub : t.subtasks) handoffs += sub.handoff.has_value();
    std::snprintf(line, sizeof line, "task %s: cost %.2f s, %zu subtask(s), %zu hand-off(s)\n", task.name.c_str(),
                  t.cost, t.subtasks.size(), handoffs);
    out << line;
    for (std::size_t i = 0; i < t.subtasks.size(); ++i) {
      const auto& sub = t.subtasks[i];
      const auto& a = sub.path.front();
      const auto& b = sub.path.back();
      std::snprintf(line, sizeof line, "  %zu. %s (%s): (%.2f, %.2f) -> (%.2f, %.2f), %.2f s", i + 1,
                    s.robots[sub.robot].name.c_str(), s.agent_types[sub.type].name.c_str(), a.x, a.y, b.x, b.y,
                    sub.duration);
      out << line;
      if (sub.handoff) {
        std::snprintf(line, sizeof line, ", then hands over at placement %d (%s) in %.2f s", sub.handoff->placement,
                      s.templates[sub.handoff->template_index].name.c_str(), sub.handoff->cost);
        out << line;
      }
      out << '\n';
    }
  }
  if (!r.schedule.events.empty()) {
    std::snprintf(line, sizeof line, "makespan %.2f s (the last dropoff)\n", r.schedule.makespan);
    out << line;
    for (std::size_t i = 0; i < r.schedule.robots.size(); ++i) {
      const schedule::RobotUse use = schedule::robot_use(r.schedule, static_cast<int>(i));
      if (use.busy() == 0.0) {
        out << "  " << s.robots[i].name << ": idle\n";
        continue;
      }
      std::snprintf(line, sizeof line, "  %s: busy %.2f s (driving %.2f s, handing over %.2f s), done at %.2f s\n",
                    s.robots[i].name.c_str(), use.busy(), use.moving, use.handing, use.finished);
      out << line;
    }
  }
  const auto& st = r.stats;
  out << "time: ";
  // Placing comes first and may take the longest (the East River's: 20 s).
  if (placing_s) {
    std::snprintf(line, sizeof line, "placement %.3f s, ", *placing_s);
    out << line;
  }
  std::snprintf(line, sizeof line,
                "templates %.3f s, roadmaps %.3f s, search %.3f s, auction %.3f s, smoothing %.3f s, schedule %.3f "
                "s; roadmap %zu vertices, %zu edges, %ld edges checked\n",
                st.templates_s, st.roadmaps_s, st.search_s, st.auction_s, st.smoothing_s, st.schedule_s,
                st.roadmap_vertices, st.roadmap_edges, st.edge_checks);
  out << line;
  if (st.lattice_states > 0) {
    std::snprintf(line, sizeof line, "car lattices searched: %ld states expanded in %.3f s (of the search's time)\n",
                  st.lattice_states, st.lattice_s);
    out << line;
  }
  if (r.method == planner::Method::ffrob) {
    std::snprintf(line, sizeof line,
                  "task-and-motion search: %ld motion queries, %ld states expanded, %ld evaluated%s\n",
                  st.motion_queries, st.ffrob.expanded, st.ffrob.evaluated,
                  st.ffrob.hill_climbing_failures ? ", hill climbing failed and best-first search took over" : "");
    out << line;
  }
}

}  // namespace

void add_plan_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan every task (Interaction Templates, or --method tmp); write DIR/plan.json");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_option("--out", options->out, "Output folder (created if missing)")->required();
  cmd->add_option("--seed", options->seed, "Seed (default: the scenario's seed, else 1)")->check(seed_check());
  cmd->add_flag("--graphml", options->graphml, "Also write DIR/roadmap.graphml, the combined roadmap");
  cmd->add_flag("--graphml-gz", options->graphml_gz,
                "Write the combined roadmap compressed, as DIR/roadmap.graphml.gz (for large roadmaps)");
  cmd->add_flag("--svg", options->svg, "Also write DIR/plan.svg (the map with the plan) and DIR/timeline.svg");
  cmd->add_flag("--png", options->png, "Also write DIR/plan.png and DIR/timeline.png (the pictures as PNG)");
  cmd->add_flag("--html", options->html,
                "Also write DIR/plan.html: the map with the robots and payloads moving along the schedule "
                "(one self-contained file; open plan.html#t=SECONDS at a time)");
  cmd->add_flag("--no-roadmap", options->no_roadmap, "Leave the roadmaps out of the pictures");
  cmd->add_option("--export", options->exports,
                  "Also export the plan to FILE (repeatable): .mcap (ROS 2, Foxglove), .csv trajectories, "
                  ".geojson or .gpkg on the map (as 'itplan export' writes them)")
      ->allow_extra_args(false);  // one file each time, so a scenario after it stays the scenario
  cmd->add_flag("--execution", options->execution,
                "Add the execution graph to plan.json: who must wait for whom at every crossing and hand-off "
                "(docs/formats.md section 11)");
  add_method_option(cmd, options->method);
  add_param_option(cmd, options->params);
  cmd->add_option("--time-limit", options->time_limit,
                  "Seconds for building and planning together; when they run out, plan.json says timeout (exit 4)")
      ->check(seconds_check());
  cmd->callback([options, &run] { run = [options] { return run_plan(*options); }; });
}

namespace {

// On a terminal, once planning has taken a second: the stage, tasks and
// legs scheduled, at most ten times a second.
std::function<void(const planner::PlanProgress&)> schedule_progress() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto shown = std::make_shared<Clock::time_point>(start);
  return [start, shown](const planner::PlanProgress& p) {
    const auto now = Clock::now();
    if (now - start < std::chrono::seconds(1) || now - *shown < std::chrono::milliseconds(100)) return;
    *shown = now;
    std::cerr << "itplan: " << p.stage << ": " << p.tasks_done << "/" << p.tasks << " tasks, " << p.legs
              << " legs scheduled";
    if (p.reorders > 0) std::cerr << ", " << p.reorders << " reordered";
    std::cerr << "          \r" << std::flush;
  };
}

}  // namespace

int run_plan(const PlanOptions& options) {
  const std::filesystem::path out(options.out);
  if (const auto problem = folder_problem(out)) return refuse_output("--out", *problem);
  // What the folder holds after this run is this run's alone, even if it fails.
  std::vector<exports::Format> export_formats;
  for (const auto& file : options.exports) {
    const run::ExportFormat chosen = run::export_format(file, std::nullopt);
    if (!chosen.format) return refuse_output("--export", chosen.problem);
    if (const auto problem = file_problem(file, {})) return refuse_output("--export", *problem);
    export_formats.push_back(*chosen.format);
  }
  if (const auto problem = remove_outputs(out, plan_output_names())) return refuse_output("--out", *problem);
  std::vector<std::filesystem::path> outputs;
  for (const auto& name : plan_output_names()) outputs.push_back(out / name);
  for (const auto& file : options.exports) outputs.push_back(file);
  remove_partials_on_signal(outputs);

  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario);
  if (!maybe) return kBadInput;
  const planner::MethodInfo& method = *planner::find_method(options.method);
  if (!options.params.empty() && !(maybe = with_params(*maybe, method, options.params))) return kBadInput;
  const io::LoadedScenario& loaded = *maybe;
  const bool progress = ::isatty(STDERR_FILENO);
  run::RunOptions run_options;
  run_options.seed = options.seed;
  run_options.method = method.method;
  if (options.time_limit) run_options.stop = core::StopCondition::after(*options.time_limit);
  run_options.stage = [progress](run::Stage stage, const run::RunResult& so_far) {
    switch (stage) {
      case run::Stage::placing:
        if (progress) std::cerr << "itplan: placing templates...\r" << std::flush;
        break;
      case run::Stage::building:
        if (so_far.placement)
          spdlog::info("placed templates automatically: estimated mean cost {:.2f} s, {} evaluations, {:.3f} s",
                       so_far.placement->objective, so_far.placement->evaluations, so_far.placement->seconds);
        if (progress) std::cerr << "itplan: building templates and roadmaps...\r" << std::flush;
        break;
      case run::Stage::planning:
        if (progress) std::cerr << "itplan: planning...                      \r" << std::flush;
        if (so_far.built == planner::Status::solved)
          spdlog::info("built {} template(s) and the combined roadmap: {} vertices, {} edges",
                       so_far.planner->scenario().templates.size(), so_far.planner->roadmap().num_vertices(),
                       so_far.planner->roadmap().num_edges());
        else
          spdlog::warn("the time limit ran out while building the roadmaps");
        break;
    }
  };
  if (progress) run_options.progress = schedule_progress();
  run::RunResult run;
  try {
    run = run::run_scenario(loaded, run_options);
  } catch (const placement::PlacementError& e) {
    report_placement_error(loaded, e);
    return kInfeasible;
  } catch (const io::InputError& e) {  // a template that cannot be built
    print_diagnostics(e);
    return kBadInput;
  }
  // Placing ran out of time: plan.json still lists every task, `timeout`.
  if (!run.planner) report_placement_timeout(options.scenario);
  const scenario::Scenario s = run::planned_scenario(loaded, run);
  const bool built = run.planner && run.built == planner::Status::solved;
  const std::uint64_t seed = run.seed;
  const planner::PlanResult& result = run.result;
  for (const auto& t : result.tasks)
    spdlog::info("task {}: {}{}", result.queried[t.task].name, planner::to_string(t.status),
                 t.message.empty() ? "" : " (" + t.message + ")");
  spdlog::debug("schedule: {} legs, {} SIPP states expanded, {} give-ways, time step {:.4f} s",
                result.stats.schedule.legs, result.stats.schedule.expansions, result.stats.schedule.give_ways,
                result.stats.schedule_time_step);
  const schedule::LegWays& ways = result.stats.schedule.ways;
  spdlog::debug(
      "schedule: legs committed clear {}, after a give-way {}, around {}, replanned {}, slow around {}, "
      "dodged {}",
      ways.clear, ways.given_way, ways.around, ways.replanned, ways.slow_around, ways.dodged);
  if (progress) std::cerr << std::string(72, ' ') << "\r" << std::flush;
  for (const auto& w : result.warnings) spdlog::warn("{}", w);

  std::filesystem::create_directories(out);
  std::string plan_text = io::plan_json(s, result, seed);
  if (options.execution) plan_text = run::plan_with_execution(s, result, plan_text);
  io::write_file_atomically(out / "plan.json", plan_text);
  std::string wrote = (out / "plan.json").string();
  if ((options.graphml || options.graphml_gz) && built) {
    const std::string graphml =
        io::roadmap_graphml(s, run.planner->roadmap(), result.queried, seed, run.planner->robot_starts());
    if (options.graphml) io::write_file_atomically(out / "roadmap.graphml", graphml);
    if (options.graphml_gz) io::write_file_atomically(out / "roadmap.graphml.gz", io::gzip(graphml));
    if (options.graphml) wrote += ", " + (out / "roadmap.graphml").string();
    if (options.graphml_gz) wrote += ", " + (out / "roadmap.graphml.gz").string();
  }
  if (options.svg || options.png || options.html) {
    render::PlanDrawing drawing = render::drawing_of(s, result);
    if (!options.no_roadmap && built) render::add_roadmap(drawing, run.planner->roadmap());
    const render::PictureOptions picture{.roadmaps = !options.no_roadmap};
    if (options.svg) {
      write_map(out / "plan.svg", s, drawing, picture);
      io::write_file_atomically(out / "timeline.svg", render::timeline_svg(s, result.schedule, result.queried));
      wrote += ", " + (out / "plan.svg").string() + ", " + (out / "timeline.svg").string();
    }
    if (options.html) {
      io::write_file_atomically(out / "plan.html",
                                render::plan_html(s, drawing, plan_text, (out / "plan.json").string(), picture));
      wrote += ", " + (out / "plan.html").string();
    }
    if (options.png) {
      write_map(out / "plan.png", s, drawing, picture);
      io::write_file_atomically(out / "timeline.png", render::timeline_png(s, result.schedule, result.queried));
      wrote += ", " + (out / "plan.png").string() + ", " + (out / "timeline.png").string();
    }
  }
  for (std::size_t i = 0; i < options.exports.size(); ++i) {
    run::write_export(s, plan_text, (out / "plan.json").string(), options.exports[i], export_formats[i], 10.0);
    wrote += ", " + options.exports[i];
  }
  print_plan_summary(std::cout, s, result, seed, run.placement ? std::optional<double>(run.placing_s()) : std::nullopt);
  std::cout << "wrote " << wrote << '\n';
  for (const auto& t : result.tasks)
    if (t.status != planner::Status::solved) std::cerr << options.scenario << ": " << t.message << '\n';
  switch (result.status) {
    case planner::Status::solved:
      return kSolved;
    case planner::Status::infeasible:
    case planner::Status::unscheduled:
    case planner::Status::pending:  // a session's, never a plan's
    case planner::Status::stranded:
      return kInfeasible;
    case planner::Status::timeout:
    case planner::Status::cancelled:
      return kTimeout;
  }
  return kInternalError;
}

}  // namespace itplan::cli
