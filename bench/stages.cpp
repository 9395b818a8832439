// Time of each planning stage (templates, roadmaps, search, auction, schedule) on the
// examples and on a generated large world, and how each grows with the number
// of samples, as ratios against the smallest size measured in the same run.
//
// Usage: itplan_bench_stages EXAMPLES_DIR
#include "LargeWorld.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/search/ItPlanner.hpp>
#include <itplan/search/ScenarioCheck.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace itplan;

namespace {

struct Row {
  std::string name;
  long samples;
  search::PlanResult result;
  double total;
};

Row run(const std::string& name, const search::Scenario& s, const std::vector<geometry::FreeSpace>& spaces) {
  const auto t0 = std::chrono::steady_clock::now();
  search::ItPlanner planner(s, spaces, s.seed.value_or(7));
  planner.setup();
  Row row{name, s.planner.prm.samples, planner.solve(), 0};
  row.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

void print(const Row& r, const Row* base) {
  const auto& st = r.result.stats;
  std::printf("%-8s %7ld %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9zu %9zu %8ld %-10s", r.name.c_str(), r.samples,
              st.templates_s, st.roadmaps_s, st.search_s, st.auction_s, st.schedule_s, r.total, st.roadmap_vertices,
              st.roadmap_edges, st.edge_checks, search::to_string(r.result.status));
  if (base) std::printf("  x%.1f time for x%.0f samples", r.total / base->total, double(r.samples) / base->samples);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "examples";
  std::printf("%-8s %7s %9s %9s %9s %9s %9s %9s %9s %9s %8s %-10s\n", "world", "samples", "templ_s", "roads_s",
              "search_s", "auct_s", "sched_s", "total_s", "vertices", "edges", "checks", "status");
  for (const char* name : {"river", "field", "lake"}) {
    const auto loaded = io::load_scenario_file(dir + "/" + name + ".yaml");
    print(run(name, loaded.scenario, loaded.free_spaces), nullptr);
  }
  std::vector<Row> rows;
  for (const long samples : {1000L, 5000L, 20000L}) {
    const search::Scenario s = bench::large_world(samples);
    auto check = search::check_scenario(s);
    if (!check.ok()) {
      for (const auto& p : check.problems) std::printf("large world: %s: %s\n", p.path.c_str(), p.message.c_str());
      return 1;
    }
    rows.push_back(run("large", s, check.free_spaces));
    print(rows.back(), rows.size() > 1 ? &rows.front() : nullptr);
  }
  for (const auto& r : rows)
    std::printf("case large_%ld_samples: time ratio to 1000 samples %.2f\n", r.samples, r.total / rows.front().total);
  return 0;
}
