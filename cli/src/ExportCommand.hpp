// `itplan export PLAN.json --scenario SCENARIO --out FILE [--format F] [--rate HZ] [--max-size MB]`
// (docs/formats.md section 10): a plan out to the tools users have.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>

namespace itplan::cli {

struct ExportOptions {
  std::string plan, scenario, out;
  std::optional<std::string> format;
  double rate = 10.0;
  double max_size_mb = 2000.0;  // an MCAP bag, as estimated (run::kDefaultMaxExportBytes)
};

void add_export_command(CLI::App& app, std::function<int()>& run);
int run_export(const ExportOptions& options);

}  // namespace itplan::cli
