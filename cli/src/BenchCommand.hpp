// `itplan bench SCENARIO --trials N --method NAME|both [--param NAME=VALUE]... --out FILE
// [--format csv|ompl] [--seed S] [--time-limit T]`: repeated trials, each with its own seed (S, S+1, ...):
// build the roadmaps, plan and schedule every task, one CSV row per trial
// (docs/formats.md section 8, bench CSV). The paper's experiments (Section V) are runs of it.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace itplan::cli {

struct BenchOptions {
  std::string scenario;
  std::string out;
  int trials = 1;
  std::string method = "it";          // a registered method, or both (each in turn for each seed)
  std::vector<std::string> params;    // NAME=VALUE, the methods' parameters
  std::optional<std::uint64_t> seed;  // of the first trial
  std::optional<double> time_limit;   // per trial, building and planning together
  std::string format = "csv";         // or ompl: OMPL's benchmark log (run/OmplLog.hpp)
};

void add_bench_command(CLI::App& app, std::function<int()>& run);
int run_bench(const BenchOptions& options);

}  // namespace itplan::cli
