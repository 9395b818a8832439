// `itplan bench --format ompl`: the trials as OMPL's benchmark log (the
// text ompl::tools::Benchmark::saveResultsToFile writes), so that OMPL's
// ompl_benchmark_statistics turns them into the database Planner Arena
// (plannerarena.org) plots and compares. Each method is a planner of the
// log, its declared parameters (planner/Methods.hpp) its common properties,
// each trial a run with the bench CSV's figures as properties
// (run/BenchRow.hpp) and OMPL's own `time`. docs/formats.md, bench.
#pragma once

#include <itplan/run/BenchRow.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::run {

struct OmplPlanner {
  planner::Method method = planner::Method::it;
  scenario::PlannerSettings settings;  // its parameters' values
  std::vector<BenchRow> runs;
};

struct OmplExperiment {
  std::string name;     // the scenario's
  std::string version;  // itplan's
  std::string host;
  std::string started;  // ISO 8601, UTC
  std::string setup;    // free text: the scenario file, the fleet
  long robots = 0, tasks = 0;
  std::uint64_t seed = 0;            // the first trial's
  std::optional<double> time_limit;  // per run; none: inf
  double total_s = 0;                // spent on all runs
  int runs_per_planner = 0;
  std::vector<OmplPlanner> planners;
};

std::string ompl_benchmark_log(const OmplExperiment& experiment);

}  // namespace itplan::run
