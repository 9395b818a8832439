#include "Placing.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"

#include <algorithm>
#include <iostream>

namespace itplan::cli {

bool has_automatic_placements(const search::Scenario& scenario) {
  return std::any_of(scenario.placements.begin(), scenario.placements.end(),
                     [](const templates::Placement& p) { return p.automatic.has_value(); });
}

Placed place_or_report(const io::LoadedScenario& loaded, const std::string& file, std::uint64_t seed,
                       const placement::PlacementOptions& options, const geometry::StopCondition& stop) {
  Placed out;
  try {
    out.report = placement::place_templates(loaded.scenario, loaded.free_spaces, seed, options, stop);
    out.status = kSolved;
  } catch (const placement::PlacementError& e) {
    std::cerr << file << ": " << e.what() << '\n';
    out.status = kInfeasible;
  } catch (const templates::TemplateError& e) {
    report_template_error(loaded, e);
    out.status = kBadInput;
  } catch (const geometry::TimeLimitReached&) {
    std::cerr << file << ": the time limit ran out while placing templates\n";
    out.status = kTimeout;
  }
  return out;
}

}  // namespace itplan::cli
