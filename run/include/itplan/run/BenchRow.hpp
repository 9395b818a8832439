// One trial's row, as `itplan bench` writes it in its CSV and the Python
// sweep returns it (docs/formats.md section 8, "bench CSV"): computed here
// once for both.
#pragma once

#include <itplan/run/Run.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace itplan::run {

struct BenchRow {
  std::uint64_t seed = kDefaultSeed;
  planner::Method method = planner::Method::it;
  planner::Status status = planner::Status::solved;
  double preprocessing_s = 0, planning_s = 0, task_planning_s = 0, schedule_s = 0;
  double makespan = 0, cost = 0;    // of a solved trial
  double makespan_lower_bound = 0;  // of a solved trial: no schedule ends earlier
  long motion_queries = 0, handoffs = 0, graph_searches = 0, edge_checks = 0;
  bool solved() const { return status == planner::Status::solved; }
};

BenchRow bench_row(const RunResult& run, planner::Method method);

// The row of a trial whose automatic placement fits nowhere: infeasible, no figures.
BenchRow unplaceable_row(std::uint64_t seed, planner::Method method);

// A figure of a trial: its CSV column, and its run property in OMPL's
// benchmark log (run/OmplLog.hpp; an empty name: not one, as the method is
// the log's planner).
struct BenchColumn {
  const char* name;       // the CSV's header
  const char* ompl;       // OMPL's property name (spaces allowed)
  const char* ompl_type;  // INTEGER, REAL, BOOLEAN or ENUM
  std::string (*field)(const BenchRow&);
  // The value in OMPL's log, where it differs from the CSV's (an enum's index).
  std::string (*ompl_field)(const BenchRow&) = nullptr;
};
// The CSV's columns in its order.
const std::vector<BenchColumn>& bench_columns();
// The values of the log's `status` enum, by index.
const std::vector<std::string>& ompl_status_names();

// The CSV's header line (without the newline) and a row's fields in its
// order; makespan, cost and the bound are empty unless the trial was solved.
const char* bench_csv_header();
std::vector<std::string> bench_csv_fields(const BenchRow& row);

}  // namespace itplan::run
