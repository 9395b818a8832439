// `itplan simulate SCENARIO --out DIR [--arrivals FILE.jsonl] [--rate PER_MINUTE --payloads N] [--seed S]
// [--window SECONDS] [--time-limit SECONDS] [--html] [fault options of execute]`: payloads revealed at their
// release times to an online
// session, replanned as they come; writes the executed history and the
// stream's figures beside the offline reference (docs/formats.md section 9).
#pragma once

#include "FaultOptions.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace itplan::cli {

struct SimulateOptions {
  std::string scenario;
  std::string out;
  std::string arrivals;         // FILE.jsonl; empty: --rate, else the scenario's tasks
  std::optional<double> rate;   // payloads per minute
  std::optional<int> payloads;  // with --rate
  std::optional<std::uint64_t> seed;
  std::optional<double> window;  // seconds
  std::optional<double> time_limit;
  bool html = false;    // DIR/plan.html of the history
  FaultOptions faults;  // any given: the history executed under them
};

void add_simulate_command(CLI::App& app, std::function<int()>& run);
int run_simulate(const SimulateOptions& options);

}  // namespace itplan::cli
