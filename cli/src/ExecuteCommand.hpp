// `itplan execute PLAN.json --scenario SCENARIO --out DIR [--delays RATE:MIN:MAX]
// [--breakdown ROBOT@T[:DURATION]]... [--close PLACEMENT@T1:T2]... [--policy keep|reorder]
// [--seed N] [--time-limit S]` (docs/formats.md section 11): the plan executed
// under faults by its execution graph; DIR/plan.json (the executed history),
// faults.csv and summary.json.
#pragma once

#include "FaultOptions.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace itplan::cli {

struct ExecuteOptions {
  std::string plan, scenario, out;
  FaultOptions faults;
  std::optional<std::uint64_t> seed;
  std::optional<double> time_limit;
};

void add_execute_command(CLI::App& app, std::function<int()>& run);
int run_execute(const ExecuteOptions& options);

}  // namespace itplan::cli
