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

const char* bench_csv_header() {
  return "seed,method,solved,preprocessing_s,planning_s,makespan,cost,motion_queries,handoffs,"
         "task_planning_s,schedule_s,graph_searches,edge_checks,status,makespan_lower_bound";
}

std::vector<std::string> bench_csv_fields(const BenchRow& r) {
  return {std::to_string(r.seed),
          planner::to_string(r.method),
          r.solved() ? "1" : "0",
          fixed(r.preprocessing_s),
          fixed(r.planning_s),
          r.solved() ? fixed(r.makespan) : "",
          r.solved() ? fixed(r.cost) : "",
          std::to_string(r.motion_queries),
          std::to_string(r.handoffs),
          fixed(r.task_planning_s),
          fixed(r.schedule_s),
          std::to_string(r.graph_searches),
          std::to_string(r.edge_checks),
          planner::to_string(r.status),
          r.solved() ? fixed(r.makespan_lower_bound) : ""};
}

}  // namespace itplan::run
