#include <itplan/planner/ScenarioTemplates.hpp>

#include <itplan/core/Rng.hpp>

namespace itplan::planner {

templates::BuiltTemplate build_scenario_template(const scenario::Scenario& scenario, std::size_t index,
                                                 std::uint64_t seed, const core::StopCondition& stop) {
  core::Rng rng(core::derive_seed(seed, core::SeedStream::template_build, index));
  return templates::build_template(scenario.templates[index], scenario.agent_types,
                                   scenario.planner.templates.template_samples, scenario.planner.prm, rng, stop);
}

}  // namespace itplan::planner
