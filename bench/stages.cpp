// Time of each planning stage (templates, roadmaps, search, auction,
// schedule) on the examples and on the generated large world, and how each
// grows with samples, robots, tasks and placements, as ratios against the
// smallest size of each series measured in the same run. The machine is
// printed first: these are absolute times on it.
//
// Usage: itplan_bench_stages EXAMPLES_DIR [--csv FILE] [--quick] [--series samples|robots|tasks|placements]
#include "Help.hpp"

#include "support/LargeWorld.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Run.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using namespace itplan;

namespace {

struct Row {
  std::string series;
  std::string name;
  long size;
  planner::PlanResult result;
  double total;
};

Row measure(const std::string& series, const std::string& name, long size, const scenario::Scenario& s,
            const std::vector<geometry::FreeSpace>& spaces) {
  // Best of three: the machine is shared; planning is deterministic.
  Row best{series, name, size, {}, 1e300};
  for (int round = 0; round < 3; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    planner::Planner planner(s, spaces, run::seed_for(s, std::nullopt));
    planner.build();
    planner::PlanResult result = planner.plan();
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (total < best.total) best.result = std::move(result), best.total = total;
  }
  return best;
}

void print(const Row& r, const Row* base, std::FILE* csv) {
  const auto& st = r.result.stats;
  std::printf("%-9s %-8s %7ld %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9zu %9zu %8ld %-10s", r.series.c_str(),
              r.name.c_str(), r.size, st.templates_s, st.roadmaps_s, st.search_s, st.auction_s, st.schedule_s, r.total,
              st.roadmap_vertices, st.roadmap_edges, st.edge_checks, planner::to_string(r.result.status));
  if (base) std::printf("  x%.1f time for x%.1f", r.total / base->total, double(r.size) / double(base->size));
  std::printf("\n");
  if (csv)
    std::fprintf(csv, "%s,%s,%ld,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%zu,%zu,%ld,%s\n", r.series.c_str(), r.name.c_str(),
                 r.size, st.templates_s, st.roadmaps_s, st.search_s, st.auction_s, st.schedule_s, r.total,
                 st.roadmap_vertices, st.roadmap_edges, st.edge_checks, planner::to_string(r.result.status));
}

std::string machine() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  std::string dir = "examples";
  std::FILE* csv = nullptr;
  bool quick = false;
  std::string only;  // one series
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv = std::fopen(argv[++i], "w");
    else if (!std::strcmp(argv[i], "--series") && i + 1 < argc)
      only = argv[++i];
    else if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else
      dir = argv[i];
  }
  std::printf("machine: %s, %u hardware threads\n", machine().c_str(), std::thread::hardware_concurrency());
  if (csv)
    std::fprintf(csv,
                 "series,world,size,templates_s,roadmaps_s,search_s,auction_s,schedule_s,total_s,vertices,edges,edge_"
                 "checks,status\n");
  std::printf("%-9s %-8s %7s %9s %9s %9s %9s %9s %9s %9s %9s %8s %-10s\n", "series", "world", "size", "templ_s",
              "roads_s", "search_s", "auct_s", "sched_s", "total_s", "vertices", "edges", "checks", "status");
  std::vector<std::pair<std::string, double>> cases;
  for (const char* name : {"river", "field", "lake"}) {
    const auto loaded = io::load_scenario_file(dir + "/" + name + ".yaml");
    const Row row = measure("example", name, loaded.scenario.planner.prm.samples, loaded.scenario, loaded.free_spaces);
    print(row, nullptr, csv);
    cases.emplace_back(std::string(name) + "_end_to_end: seconds (paper: 0.33 s pre-processing alone)", row.total);
  }
  struct Series {
    std::string name;
    std::vector<long> sizes;
  };
  const std::vector<Series> series = quick ? std::vector<Series>{{"samples", {1000, 4000}}, {"robots", {4, 8}}}
                                           : std::vector<Series>{{"samples", {1000, 4000, 16000, 64000}},
                                                                 {"robots", {4, 8, 16, 32}},
                                                                 {"tasks", {1, 2, 4, 8}},
                                                                 {"placements", {2, 4, 8, 16}}};
  for (const auto& [what, sizes] : series) {
    if (!only.empty() && what != only) continue;
    std::vector<Row> rows;
    for (const long n : sizes) {
      long samples = 2000;
      bench::LargeWorldSize size;
      if (what == "samples") samples = n;
      if (what == "robots") size.trucks_per_bank = static_cast<int>(n / 2 - 1), size.boats = 2;  // n robots in all
      if (what == "tasks") size.tasks = static_cast<int>(n);
      if (what == "placements") size.docks_per_bank = static_cast<int>(n / 2);
      const scenario::Scenario s = bench::large_world(samples, size);
      auto check = scenario::check_scenario(s);
      if (!check.ok()) {
        for (const auto& p : check.problems) std::printf("large world: %s: %s\n", p.path.c_str(), p.message.c_str());
        return 1;
      }
      rows.push_back(measure(what, "large", n, s, check.free_spaces));
      print(rows.back(), rows.size() > 1 ? &rows.front() : nullptr, csv);
    }
    for (const auto& r : rows)
      cases.emplace_back(
          "large_" + what + "_" + std::to_string(r.size) + ": time ratio to " + std::to_string(rows.front().size),
          r.total / rows.front().total);
  }
  if (csv) std::fclose(csv);
  for (const auto& [name, value] : cases) std::printf("case %s %.4f\n", name.c_str(), value);
  return 0;
}
