// Alg. 1 for a scenario's templates with a run's seed: one definition, so
// that the planner and placement (which needs the templates' ways before
// any planner exists) build the same roadmaps.
#pragma once

#include <itplan/scenario/Scenario.hpp>
#include <itplan/templates/TemplateBuilder.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace itplan::planner {

// Template `index` of the scenario, built from its own seed stream: its
// first variant (every participant of its first type; templates::variants).
// Throws templates::TemplateError, and core::Stopped when `stop` expires.
templates::BuiltTemplate build_scenario_template(const scenario::Scenario& scenario, std::size_t index,
                                                 std::uint64_t seed, const core::StopCondition& stop = {});
// Every variant of template `index`, each from a seed stream of its own
// (the first's is build_scenario_template's), each with `spec` = index.
std::vector<templates::BuiltTemplate> build_scenario_template_variants(const scenario::Scenario& scenario,
                                                                       std::size_t index, std::uint64_t seed,
                                                                       const core::StopCondition& stop = {});

}  // namespace itplan::planner
