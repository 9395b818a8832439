// `itplan bench SCENARIO --trials N --method it|tmp|both --out FILE.csv [--seed S]
// [--time-limit T]`: repeated trials, each with its own seed (S, S+1, ...):
// build the roadmaps, plan and schedule every task, one CSV row per trial
// (docs/formats.md section 8, bench CSV). The paper's experiments (Section V) are runs of it.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace itplan::cli {

struct BenchOptions {
  std::string scenario;
  std::string out;
  int trials = 1;
  std::string method = "it";          // it, tmp, or both (it then tmp for each seed)
  std::optional<std::uint64_t> seed;  // of the first trial
  std::optional<double> time_limit;   // per trial, building and planning together
};

void add_bench_command(CLI::App& app, std::function<int()>& run);
int run_bench(const BenchOptions& options);

}  // namespace itplan::cli
