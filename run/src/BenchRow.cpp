#include <itplan/run/BenchRow.hpp>

#include <itplan/core/Numbers.hpp>

#include <algorithm>

namespace itplan::run {
namespace {

// Six decimals whatever the locale (a decimal comma would split the field).
std::string fixed(double v) { return core::fixed_text(v, 6); }

}  // namespace

BenchRow bench_row(const RunResult& run, planner::Method method) {
  BenchRow row;
  row.seed = run.seed;
  row.method = method;
  row.status = run.status();
  row.preprocessing_s = run.preprocessing_s();
  if (!run.planner) return row;  // placing ran out of time
  const planner::PlanResult& r = run.result;
  const auto& st = r.stats;
  row.task_planning_s = st.task_planning_s();
  row.schedule_s = st.schedule_s;
  row.planning_s = st.planning_s();
  row.makespan = r.schedule.makespan;
  row.makespan_lower_bound = st.makespan_bound.value;
  for (const auto& task : r.tasks) {
    row.cost += task.cost;
    for (const auto& s : task.subtasks) row.handoffs += s.handoff.has_value();
  }
  row.motion_queries = st.motion_queries;
  row.graph_searches = st.graph_searches;
  row.edge_checks = st.edge_checks;
  return row;
}

BenchRow unplaceable_row(std::uint64_t seed, planner::Method method) {
  BenchRow row;
  row.seed = seed;
  row.method = method;
  row.status = planner::Status::infeasible;
  return row;
}

namespace {

std::string if_solved(const BenchRow& r, double v) { return r.solved() ? fixed(v) : ""; }

// The position of a status in the enum OMPL's log declares.
std::string status_index(const BenchRow& r) {
  const auto& names = ompl_status_names();
  return std::to_string(std::find(names.begin(), names.end(), planner::to_string(r.status)) - names.begin());
}

}  // namespace

// One list, so a column's name, its type and its value cannot drift apart.
const std::vector<BenchColumn>& bench_columns() {
  static const std::vector<BenchColumn> columns{
      {"seed", "seed", "INTEGER", [](const BenchRow& r) { return std::to_string(r.seed); }},
      {"method", "", "", [](const BenchRow& r) { return std::string(planner::to_string(r.method)); }},
      {"solved", "solved", "BOOLEAN", [](const BenchRow& r) { return std::string(r.solved() ? "1" : "0"); }},
      {"preprocessing_s", "preprocessing time", "REAL", [](const BenchRow& r) { return fixed(r.preprocessing_s); }},
      {"planning_s", "planning time", "REAL", [](const BenchRow& r) { return fixed(r.planning_s); }},
      {"makespan", "makespan", "REAL", [](const BenchRow& r) { return if_solved(r, r.makespan); }},
      {"cost", "cost", "REAL", [](const BenchRow& r) { return if_solved(r, r.cost); }},
      {"motion_queries", "motion queries", "INTEGER",
       [](const BenchRow& r) { return std::to_string(r.motion_queries); }},
      {"handoffs", "handoffs", "INTEGER", [](const BenchRow& r) { return std::to_string(r.handoffs); }},
      {"task_planning_s", "task planning time", "REAL", [](const BenchRow& r) { return fixed(r.task_planning_s); }},
      {"schedule_s", "schedule time", "REAL", [](const BenchRow& r) { return fixed(r.schedule_s); }},
      {"graph_searches", "graph searches", "INTEGER",
       [](const BenchRow& r) { return std::to_string(r.graph_searches); }},
      {"edge_checks", "edge checks", "INTEGER", [](const BenchRow& r) { return std::to_string(r.edge_checks); }},
      {"status", "status", "ENUM", [](const BenchRow& r) { return std::string(planner::to_string(r.status)); },
       status_index},
      {"makespan_lower_bound", "makespan lower bound", "REAL",
       [](const BenchRow& r) { return if_solved(r, r.makespan_lower_bound); }},
  };
  return columns;
}

const std::vector<std::string>& ompl_status_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto s :
         {planner::Status::solved, planner::Status::infeasible, planner::Status::unscheduled, planner::Status::timeout,
          planner::Status::cancelled, planner::Status::pending, planner::Status::stranded})
      out.emplace_back(planner::to_string(s));
    return out;
  }();
  return names;
}

const char* bench_csv_header() {
  static const std::string header = [] {
    std::string out;
    for (const BenchColumn& c : bench_columns()) out += (out.empty() ? "" : ",") + std::string(c.name);
    return out;
  }();
  return header.c_str();
}

std::vector<std::string> bench_csv_fields(const BenchRow& r) {
  std::vector<std::string> fields;
  for (const BenchColumn& c : bench_columns()) fields.push_back(c.field(r));
  return fields;
}

}  // namespace itplan::run
