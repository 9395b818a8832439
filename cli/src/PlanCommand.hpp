// `itplan plan SCENARIO --out DIR [--seed N] [--graphml] [--svg] [--png] [--html] [--execution] [--method NAME]
// [--param NAME=VALUE]... [--time-limit S]`: plans and schedules every task with Interaction Templates (or the FFRob
// baseline) and writes DIR/plan.json (and roadmap.graphml).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace itplan::cli {

struct PlanOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  bool graphml = false;
  bool graphml_gz = false;           // roadmap.graphml.gz instead
  bool svg = false;                  // plan.svg and timeline.svg
  bool png = false;                  // plan.png and timeline.png
  bool html = false;                 // plan.html, the animated viewer
  bool no_roadmap = false;           // leave the roadmaps out of the pictures
  bool execution = false;            // plan.json with its execution graph
  std::optional<double> time_limit;  // seconds for building and planning together
  std::string method = "it";         // a registered method (planner/Methods.hpp)
  std::vector<std::string> params;   // NAME=VALUE, the method's parameters
  std::vector<std::string> exports;  // files to export the plan to (docs/formats.md section 10)
};

void add_plan_command(CLI::App& app, std::function<int()>& run);
int run_plan(const PlanOptions& options);

}  // namespace itplan::cli
