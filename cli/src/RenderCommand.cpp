#include "RenderCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "Outputs.hpp"
#include "Pictures.hpp"
#include "PlanFile.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace itplan::cli {

void add_render_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Draw a scenario (or a world alone), with a plan if given, as SVG or PNG, or play it in an HTML viewer");
  cmd->add_option("SCENARIO", options->scenario,
                  "Scenario file (YAML, FORMATS version 1), or a world alone ('itplan import-map' writes one)")
      ->required();
  cmd->add_option("--plan", options->plan, "plan.json written by 'itplan plan' for this scenario");
  cmd->add_option("--out", options->out,
                  "Picture to write: FILE.svg, FILE.png, or FILE.html (the animated viewer; needs --plan)")
      ->required();
  cmd->callback([options, &run] { run = [options] { return run_render(*options); }; });
}

int run_render(const RenderOptions& options) {
  if (const auto problem = file_problem(options.out, {".svg", ".png", ".html"}))
    return refuse_output("--out", *problem);
  const bool html = std::filesystem::path(options.out).extension() == ".html";
  if (html && options.plan.empty())
    return refuse_output("--out", "the viewer (" + options.out + ") plays a schedule: give it --plan plan.json");
  remove_partials_on_signal({options.out});
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario, {.world_only = true});
  if (!maybe) return kBadInput;
  io::LoadedScenario& loaded = *maybe;
  render::PlanDrawing drawing;
  if (!options.plan.empty()) {
    const std::optional<std::string> plan = read_plan_file(options.plan);
    if (!plan) return kBadInput;
    try {
      std::string note;
      loaded.scenario = render::with_plan_placements(loaded.scenario, *plan, options.plan, note);
      if (!note.empty()) std::cout << options.plan << ": " << note << '\n';
      drawing = render::drawing_from_plan_json(loaded.scenario, *plan, options.plan);
      if (html) {
        io::write_file_atomically(options.out, render::plan_html(loaded.scenario, drawing, *plan, options.plan));
        std::cout << "wrote " << options.out << '\n';
        return kSolved;
      }
    } catch (const io::InputError& e) {
      return report_bad_input(e, options.plan);
    }
  }
  write_map(options.out, loaded.scenario, drawing, {});
  std::cout << "wrote " << options.out << '\n';
  return kSolved;
}

}  // namespace itplan::cli
