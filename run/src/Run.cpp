#include <itplan/io/TemplateDiagnostic.hpp>
#include <itplan/planner/PlanQuery.hpp>
#include <itplan/run/Run.hpp>

namespace itplan::run {

std::uint64_t seed_for(const scenario::Scenario& scenario, std::optional<std::uint64_t> given) {
  return given.value_or(scenario.seed.value_or(kDefaultSeed));
}

double RunResult::preprocessing_s() const { return placing_s() + (planner ? result.stats.preprocessing_s() : 0.0); }

RunResult build_scenario(const io::LoadedScenario& loaded, const RunOptions& options) {
  RunResult out;
  out.seed = seed_for(loaded.scenario, options.seed);
  const auto tell = [&](Stage s) {
    if (options.stage) options.stage(s, out);
  };
  try {
    scenario::Scenario scenario = loaded.scenario;
    if (placement::has_automatic_placements(scenario)) {
      tell(Stage::placing);
      out.placement = placement::place_templates(scenario, loaded.free_spaces, out.seed, options.placing, options.stop);
      if (out.placement->status != planner::Status::solved) return out;
      scenario = placement::with_placements(std::move(scenario), *out.placement);
    }
    out.planner.emplace(std::move(scenario), loaded.free_spaces, out.seed);
    tell(Stage::building);
    out.built = out.planner->build(options.stop);
  } catch (const templates::TemplateError& e) {
    throw io::InputError({io::template_diagnostic(loaded, e)});
  }
  return out;
}

RunResult run_scenario(const io::LoadedScenario& loaded, const RunOptions& options) {
  RunResult out = build_scenario(loaded, options);
  if (!out.planner) {
    out.result.method = options.method;
    out.result.queried = loaded.scenario.tasks;
    planner::mark_unplanned(out.result, 0, out.placement->status);
    return out;
  }
  if (options.stage) options.stage(Stage::planning, out);
  planner::PlanRequest request{.method = options.method, .stop = options.stop};
  request.progress = options.progress;
  out.result = planner::plan_or_unplanned(*out.planner, out.built, request);
  return out;
}

scenario::Scenario planned_scenario(const io::LoadedScenario& loaded, const RunResult& run) {
  if (run.planner) return run.planner->scenario();
  scenario::Scenario s = loaded.scenario;
  std::erase_if(s.placements, [](const templates::Placement& p) { return !p.pose; });
  return s;
}

}  // namespace itplan::run
