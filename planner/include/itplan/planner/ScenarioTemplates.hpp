// Alg. 1 for a scenario's templates with a run's seed: one definition, so
// that the planner and placement (which needs the templates' ways before
// any planner exists) build the same roadmaps.
#pragma once

#include <itplan/scenario/Scenario.hpp>
#include <itplan/templates/TemplateBuilder.hpp>

#include <cstddef>
#include <cstdint>

namespace itplan::planner {

// Template `index` of the scenario, built from its own seed stream.
// Throws templates::TemplateError, and core::Stopped when `stop` expires.
templates::BuiltTemplate build_scenario_template(const scenario::Scenario& scenario, std::size_t index,
                                                 std::uint64_t seed, const core::StopCondition& stop = {});

}  // namespace itplan::planner
