#include "FaultOptions.hpp"

#include <itplan/Error.hpp>

#include <iostream>

namespace itplan::cli {

void add_fault_options(CLI::App* cmd, FaultOptions& options) {
  cmd->add_option("--delays", options.delays,
                  "RATE:MIN:MAX: while a robot drives, stops come RATE a second (Poisson, seeded), each held for "
                  "MIN to MAX seconds");
  cmd->add_option("--breakdown", options.breakdowns,
                  "ROBOT@T[:DURATION]: the robot stops where it is at T for DURATION seconds (for good without "
                  "one); repeat for more")
      ->allow_extra_args(false);
  cmd->add_option("--close", options.closures,
                  "PLACEMENT@T1:T2: no hand-off may begin at the placement (its index) from T1 to T2; repeat for more")
      ->allow_extra_args(false);
  cmd->add_option("--policy", options.policy,
                  "keep: every crossing in the planned order; reorder (default): a robot waiting at a crossing for "
                  "a late one goes first when that is safe and the late one would not wait for it; replan: as "
                  "reorder, and the online session is told of each breakdown and closure as it happens and plans "
                  "what has not begun again around it")
      ->check(CLI::IsMember(run::execution_policies()));
}

std::optional<execution::Faults> faults_of(const FaultOptions& o, const scenario::Scenario& s, std::size_t placements) {
  std::vector<std::string> robots;
  for (const auto& r : s.robots) robots.push_back(r.name);
  execution::Faults faults;
  const char* option = "--delays";
  try {
    if (o.delays) faults.delays = execution::parse_delays(*o.delays);
    option = "--breakdown";
    for (const auto& b : o.breakdowns) faults.breakdowns.push_back(execution::parse_breakdown(b, robots));
    option = "--close";
    for (const auto& c : o.closures)
      faults.closures.push_back(execution::parse_closure(c, static_cast<int>(placements)));
  } catch (const UsageError& e) {
    std::cerr << "itplan: " << option << ": " << e.what() << '\n';
    return std::nullopt;
  }
  return faults;
}

}  // namespace itplan::cli
