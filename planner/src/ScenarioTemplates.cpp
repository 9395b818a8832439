#include <itplan/planner/ScenarioTemplates.hpp>

#include <itplan/geometry/Rng.hpp>

namespace itplan::planner {

templates::BuiltTemplate build_scenario_template(const scenario::Scenario& scenario, std::size_t index,
                                                 std::uint64_t seed, const geometry::StopCondition& stop) {
  geometry::Rng rng(geometry::derive_seed(seed, geometry::SeedStream::template_build, index));
  return templates::build_template(scenario.templates[index], scenario.agent_types,
                                   scenario.planner.templates.template_samples, scenario.planner.prm, rng, stop);
}

}  // namespace itplan::planner
