// The human summary of a loaded scenario that `itplan validate` prints.
#pragma once

#include <itplan/io/ScenarioLoader.hpp>

#include <ostream>
#include <string>

namespace itplan::cli {

void print_scenario_summary(std::ostream& out, const std::string& file, const io::LoadedScenario& loaded);

}  // namespace itplan::cli
