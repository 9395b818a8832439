#include <itplan/run/BenchRow.hpp>

#include <itplan/core/Numbers.hpp>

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
  row.task_planning_s = st.search_s + st.auction_s + st.smoothing_s;
  row.schedule_s = st.schedule_s;
  row.planning_s = row.task_planning_s + row.schedule_s;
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

// The CSV's columns, each with its field: one list, so a column's name and
// its value cannot drift apart. Makespan, cost and the bound only of a solved trial.
struct Column {
  const char* name;
  std::string (*field)(const BenchRow&);
};
std::string if_solved(const BenchRow& r, double v) { return r.solved() ? fixed(v) : ""; }
const Column kColumns[] = {
    {"seed", [](const BenchRow& r) { return std::to_string(r.seed); }},
    {"method", [](const BenchRow& r) { return std::string(planner::to_string(r.method)); }},
    {"solved", [](const BenchRow& r) { return std::string(r.solved() ? "1" : "0"); }},
    {"preprocessing_s", [](const BenchRow& r) { return fixed(r.preprocessing_s); }},
    {"planning_s", [](const BenchRow& r) { return fixed(r.planning_s); }},
    {"makespan", [](const BenchRow& r) { return if_solved(r, r.makespan); }},
    {"cost", [](const BenchRow& r) { return if_solved(r, r.cost); }},
    {"motion_queries", [](const BenchRow& r) { return std::to_string(r.motion_queries); }},
    {"handoffs", [](const BenchRow& r) { return std::to_string(r.handoffs); }},
    {"task_planning_s", [](const BenchRow& r) { return fixed(r.task_planning_s); }},
    {"schedule_s", [](const BenchRow& r) { return fixed(r.schedule_s); }},
    {"graph_searches", [](const BenchRow& r) { return std::to_string(r.graph_searches); }},
    {"edge_checks", [](const BenchRow& r) { return std::to_string(r.edge_checks); }},
    {"status", [](const BenchRow& r) { return std::string(planner::to_string(r.status)); }},
    {"makespan_lower_bound", [](const BenchRow& r) { return if_solved(r, r.makespan_lower_bound); }},
};

}  // namespace

const char* bench_csv_header() {
  static const std::string header = [] {
    std::string out;
    for (const Column& c : kColumns) out += (out.empty() ? "" : ",") + std::string(c.name);
    return out;
  }();
  return header.c_str();
}

std::vector<std::string> bench_csv_fields(const BenchRow& r) {
  std::vector<std::string> fields;
  for (const Column& c : kColumns) fields.push_back(c.field(r));
  return fields;
}

}  // namespace itplan::run
