#include <itplan/planner/ScenarioTemplates.hpp>

#include <itplan/core/Rng.hpp>

namespace itplan::planner {

namespace {

templates::BuiltTemplate build_variant(const scenario::Scenario& scenario, std::size_t index,
                                       const templates::TemplateSpec& variant, std::size_t number, std::uint64_t seed,
                                       const core::StopCondition& stop) {
  // The first variant keeps the stream a template of one type per participant always had.
  core::Rng rng(core::derive_seed(seed, core::SeedStream::template_build, index + (std::uint64_t{number} << 32)));
  templates::BuiltTemplate built = templates::build_template(
      variant, scenario.agent_types, scenario.planner.templates.template_samples, scenario.planner.prm, rng, stop);
  built.spec = index;
  return built;
}

}  // namespace

templates::BuiltTemplate build_scenario_template(const scenario::Scenario& scenario, std::size_t index,
                                                 std::uint64_t seed, const core::StopCondition& stop) {
  return build_variant(scenario, index, templates::variants(scenario.templates[index]).front(), 0, seed, stop);
}

std::vector<templates::BuiltTemplate> build_scenario_template_variants(const scenario::Scenario& scenario,
                                                                       std::size_t index, std::uint64_t seed,
                                                                       const core::StopCondition& stop) {
  std::vector<templates::BuiltTemplate> out;
  const auto all = templates::variants(scenario.templates[index]);
  for (std::size_t v = 0; v < all.size(); ++v) {
    stop.check();
    out.push_back(build_variant(scenario, index, all[v], v, seed, stop));
  }
  return out;
}

}  // namespace itplan::planner
