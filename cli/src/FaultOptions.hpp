// The fault options `itplan execute` and `itplan simulate` share
// (docs/formats.md section 11): --delays, --breakdown, --close, --policy.
#pragma once

#include <itplan/execution/Faults.hpp>
#include <itplan/run/Execute.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace itplan::cli {

struct FaultOptions {
  std::optional<std::string> delays;
  std::vector<std::string> breakdowns, closures;
  std::string policy = run::kDefaultExecutionPolicy;

  bool any() const { return delays || !breakdowns.empty() || !closures.empty(); }
};

void add_fault_options(CLI::App* cmd, FaultOptions& options);

// The faults the options name, of the scenario's robots and `placements`
// placements; on a bad one prints it with what was expected and returns nothing.
std::optional<execution::Faults> faults_of(const FaultOptions& options, const scenario::Scenario& s,
                                           std::size_t placements);

}  // namespace itplan::cli
