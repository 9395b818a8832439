// `itplan place SCENARIO --out FILE [--seed N] [--sampled-tasks N] [--time-limit S]`:
// resolves the scenario's automatic placements (placement/AutoPlacement.hpp)
// and writes the scenario with their poses, which loads and plans as it is;
// then plans it to confirm the estimate.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace itplan::cli {

struct PlaceOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  long sampled_tasks = 0;
  std::optional<double> time_limit;
};

void add_place_command(CLI::App& app, std::function<int()>& run);
int run_place(const PlaceOptions& options);

}  // namespace itplan::cli
