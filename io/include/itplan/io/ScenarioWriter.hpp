// A scenario as YAML (docs/formats.md section 1) that loads back to the same
// values: what `itplan place` writes once automatic placements have poses.
// Numbers are the shortest text that reads back as the same double.
#pragma once

#include <itplan/scenario/Scenario.hpp>

#include <string>

namespace itplan::io {

// Every placement must have a pose or an `auto` request; poses are written when set.
std::string scenario_yaml(const scenario::Scenario& scenario);

// A YAML double-quoted string.
std::string yaml_quoted(const std::string& text);

// The `world:` section alone, as scenario_yaml writes it.
std::string world_yaml(const geometry::World& world);

}  // namespace itplan::io
