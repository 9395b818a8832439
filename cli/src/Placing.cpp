#include "Placing.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"

#include <algorithm>
#include <iostream>

namespace itplan::cli {

void report_placement_error(const io::LoadedScenario& loaded, const placement::PlacementError& e) {
  std::cerr << loaded.source.error("placements[" + std::to_string(e.placement()) + "].auto", e.reason()).str() << '\n';
}

std::optional<run::RunResult> build_or_report(const io::LoadedScenario& loaded, const run::RunOptions& options,
                                              int& status) {
  try {
    return run::build_scenario(loaded, options);
  } catch (const placement::PlacementError& e) {
    report_placement_error(loaded, e);
    status = kInfeasible;
  } catch (const io::InputError& e) {  // a template that cannot be built
    print_diagnostics(e);
    status = kBadInput;
  }
  return std::nullopt;
}

Placed place_or_report(const io::LoadedScenario& loaded, const std::string& file, std::uint64_t seed,
                       const placement::PlacementOptions& options, const core::StopCondition& stop) {
  Placed out;
  try {
    placement::PlacementReport report =
        placement::place_templates(loaded.scenario, loaded.free_spaces, seed, options, stop);
    if (report.status != planner::Status::solved) {
      report_placement_timeout(file);
      out.status = kTimeout;
      return out;
    }
    out.report = std::move(report);
    out.status = kSolved;
  } catch (const placement::PlacementError& e) {
    report_placement_error(loaded, e);
    out.status = kInfeasible;
  } catch (const templates::TemplateError& e) {
    report_template_error(loaded, e);
    out.status = kBadInput;
  }
  return out;
}

}  // namespace itplan::cli
