// The log's layout is OMPL's (Benchmark::saveResultsToStream), as its reader
// ompl_benchmark_statistics parses it: a header of lines it finds by their
// trailing words, then per planner its common properties, its run
// properties as "NAME TYPE" and one line per run of values each ended by
// "; " (empty: unknown, as for the makespan of a trial not solved).
#include <itplan/core/Numbers.hpp>
#include <itplan/planner/Methods.hpp>
#include <itplan/run/OmplLog.hpp>

#include <sstream>

namespace itplan::run {

std::string ompl_benchmark_log(const OmplExperiment& e) {
  std::ostringstream out = core::text_stream();
  out << "itplan version " << e.version << "\n"
      << "Experiment " << (e.name.empty() ? "scenario" : e.name) << "\n"
      << "2 experiment properties\n"
      << "robots INTEGER = " << e.robots << "\n"
      << "tasks INTEGER = " << e.tasks << "\n"
      << "Running on " << (e.host.empty() ? "UNKNOWN" : e.host) << "\n"
      << "Starting at " << e.started << "\n"
      << "<<<|\n"
      << e.setup << (e.setup.empty() || e.setup.back() == '\n' ? "" : "\n") << "|>>>\n"
      << e.seed << " is the random seed\n"
      << (e.time_limit ? core::exact_text(*e.time_limit) : "inf") << " seconds per run\n"
      << "inf MB per run\n"
      << e.runs_per_planner << " runs per planner\n"
      << core::fixed_text(e.total_s, 6) << " seconds spent to collect the data\n"
      << "1 enum type\n"
      << "status";
  for (const std::string& s : ompl_status_names()) out << '|' << s;
  out << "\n" << e.planners.size() << " planners\n";
  std::vector<const BenchColumn*> properties;
  for (const BenchColumn& c : bench_columns())
    if (*c.ompl) properties.push_back(&c);
  for (const OmplPlanner& p : e.planners) {
    const planner::MethodInfo& method = planner::method_info(p.method);
    out << "itplan_" << method.name << "\n" << method.params.size() << " common properties\n";
    for (const planner::MethodParam& param : method.params) out << param.name << " = " << param.get(p.settings) << "\n";
    // OMPL's `time` (what Planner Arena plots first): the whole trial.
    out << properties.size() + 1 << " properties for each run\ntime REAL\n";
    for (const BenchColumn* c : properties) out << c->ompl << ' ' << c->ompl_type << "\n";
    out << p.runs.size() << " runs\n";
    for (const BenchRow& r : p.runs) {
      out << core::fixed_text(r.preprocessing_s + r.planning_s, 6) << "; ";
      for (const BenchColumn* c : properties) out << (c->ompl_field ? c->ompl_field(r) : c->field(r)) << "; ";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace itplan::run
