// Time of each planning stage (templates, roadmaps, search, auction) on the
// examples and on a generated large world, and how each grows with the number
// of samples, as ratios against the smallest size measured in the same run.
//
// Usage: itplan_bench_stages EXAMPLES_DIR
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/search/ItPlanner.hpp>
#include <itplan/search/ScenarioCheck.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

using namespace itplan;

namespace {

// 500 m x 500 m: a river winding north, 100 rectangular obstacles on land,
// three docks on either bank, three trucks a side and two boats.
search::Scenario large_world(long samples) {
  search::Scenario s;
  s.name = "large";
  s.world.bounds = {0, 0, 500, 500};
  s.world.default_terrain = "land";
  auto centre = [](double y) { return 250 + 40 * std::sin(y / 60); };
  auto slope = [](double y) { return 40.0 / 60 * std::cos(y / 60); };
  const double half = 10;
  geometry::Polygon river;
  for (double y = 0; y <= 500; y += 10) river.emplace_back(centre(y) - half, y);
  for (double y = 500; y >= 0; y -= 10) river.emplace_back(centre(y) + half, y);
  s.world.terrain.push_back({"water", river, {}});
  s.agent_types.push_back({"truck", {"land"}, geometry::BoxFootprint{2, 1}, 1.5, 1.0});
  s.agent_types.push_back({"boat", {"water"}, geometry::BoxFootprint{3, 1.2}, 2.0, 1.0});
  for (int i = 0; i < 3; ++i) {
    s.robots.push_back({"west" + std::to_string(i), "truck", {30.0, 100.0 + 150 * i, 0}});
    s.robots.push_back({"east" + std::to_string(i), "truck", {470.0, 100.0 + 150 * i, std::numbers::pi}});
  }
  for (int i = 0; i < 2; ++i)
    s.robots.push_back({"boat" + std::to_string(i), "boat", {centre(150.0 + 200 * i), 150.0 + 200 * i, std::numbers::pi / 2}});
  geometry::Rng rng(2024);
  while (s.world.obstacles.size() < 100) {
    const double x = rng.uniform(10, 490), y = rng.uniform(10, 490), w = rng.uniform(3, 10), h = rng.uniform(3, 10);
    // Keep the river banks, the task row and the robots' starts clear.
    bool clear = std::abs(x - centre(y)) > half + 25 && std::abs(x + w - centre(y)) > half + 25 && std::abs(y - 250) > 12;
    for (const auto& r : s.robots)
      clear = clear && !(r.start.x > x - 4 && r.start.x < x + w + 4 && r.start.y > y - 4 && r.start.y < y + h + 4);
    if (clear) s.world.obstacles.push_back({{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}});
  }
  s.templates.push_back({"dock", 4.0, {{"truck", {-8, 0, 0}, {-1.8, 0, 0}}, {"boat", {8, 0, std::numbers::pi}, {2.0, 0, std::numbers::pi}}}});
  for (const double y : {100.0, 250.0, 400.0}) {
    const double heading = std::atan2(-slope(y), 1.0);
    s.placements.push_back({"dock", geometry::Pose2{centre(y) - half, y, heading}, std::nullopt});
    s.placements.push_back({"dock", geometry::Pose2{centre(y) + half, y, heading + std::numbers::pi}, std::nullopt});
  }
  s.tasks.push_back({"crate", {20, 250}, {480, 250}, 1.0});
  s.planner.prm.samples = samples;
  return s;
}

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
  std::printf("%-8s %7ld %9.4f %9.4f %9.4f %9.4f %9.4f %9zu %9zu %8ld %-10s", r.name.c_str(), r.samples, st.templates_s,
              st.roadmaps_s, st.search_s, st.auction_s, r.total, st.roadmap_vertices, st.roadmap_edges, st.edge_checks,
              search::to_string(r.result.status));
  if (base) std::printf("  x%.1f time for x%.0f samples", r.total / base->total, double(r.samples) / base->samples);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "examples";
  std::printf("%-8s %7s %9s %9s %9s %9s %9s %9s %9s %8s %-10s\n", "world", "samples", "templ_s", "roads_s", "search_s",
              "auct_s", "total_s", "vertices", "edges", "checks", "status");
  for (const char* name : {"river", "field", "lake"}) {
    const auto loaded = io::load_scenario_file(dir + "/" + name + ".yaml");
    print(run(name, loaded.scenario, loaded.free_spaces), nullptr);
  }
  std::vector<Row> rows;
  for (const long samples : {1000L, 5000L, 20000L}) {
    const search::Scenario s = large_world(samples);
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
