// `itplan render SCENARIO [--plan plan.json] --out FILE.svg|FILE.png`: draws
// a scenario alone or with a plan.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace itplan::cli {

struct RenderOptions {
  std::string scenario;
  std::string plan;  // empty: the scenario alone
  std::string out;
};

void add_render_command(CLI::App& app, std::function<int()>& run);
int run_render(const RenderOptions& options);

}  // namespace itplan::cli
