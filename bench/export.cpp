// Exports (docs/performance.md, "Exports"): the fleet worlds planned once,
// then their plan written as each export format, timed and weighed. Each
// format's time is a ratio to writing plan.json itself in the same
// process; sizes are per robot-hour of schedule (robots times the
// schedule's length).
//
// Usage: itplan_bench_export [--sizes 25x6,100x20,250x50] [--rate HZ] (default 10)
#include "Help.hpp"

#include "support/FleetWorld.hpp"

#include <itplan/export/Csv.hpp>
#include <itplan/export/Mcap.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/maps/PlanGeodata.hpp>
#include <itplan/run/Run.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace itplan;

namespace {

double seconds_of(const std::function<void()>& f, int repeats) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}

std::vector<bench::FleetSize> sizes_of(const std::string& text) {
  std::vector<bench::FleetSize> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    bench::FleetSize s;
    if (std::sscanf(item.c_str(), "%dx%d", &s.robots, &s.payloads) == 2) out.push_back(s);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  std::string sizes = "25x6,100x20,250x50";
  double rate = 10.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--sizes") == 0) sizes = argv[i + 1];
    if (std::strcmp(argv[i], "--rate") == 0) rate = std::atof(argv[i + 1]);
  }
  const auto dir = std::filesystem::temp_directory_path() / "itplan-bench-export";
  std::filesystem::create_directories(dir);
  std::printf("%-14s %6s %9s %9s | %-8s %9s %9s %10s %12s\n", "world", "robots", "horizon_s", "robot_h", "format",
              "time_s", "x_json", "size_MB", "MB_per_rob_h");
  for (const auto& size : sizes_of(sizes)) {
    const scenario::Scenario world = bench::fleet_world(size);
    const io::LoadedScenario loaded = io::load_scenario_text(io::scenario_yaml(world), world.name + ".yaml");
    const run::RunResult run = run::run_scenario(loaded, {});
    const scenario::Scenario& s = run.planner->scenario();
    const std::string text = io::plan_json(s, run.result, run.seed);
    const io::PlanRecord plan = io::read_plan_record(s, text, "plan.json");
    const double robot_hours = static_cast<double>(plan.robots.size()) * plan.horizon / 3600.0;
    // The baseline: plan.json itself, written as `itplan plan` writes it.
    const double json_s = seconds_of([&] { (void)io::plan_json(s, run.result, run.seed); }, 3);
    struct Case {
      const char* format;
      std::function<std::uint64_t()> write;  // bytes
    };
    const std::vector<Case> cases{
        {"plan.json", [&] { return static_cast<std::uint64_t>(io::plan_json(s, run.result, run.seed).size()); }},
        {"csv", [&] { return static_cast<std::uint64_t>(exports::trajectories_csv(plan).size()); }},
        {"mcap",
         [&] {
           std::ostringstream out;
           return exports::write_plan_mcap(out, s, plan, rate, "itplan bench").bytes;
         }},
        {"geojson",
         [&] {
           maps::write_plan_geodata(plan, s.world.georef, dir / "plan.geojson", maps::GeodataFormat::geojson);
           return static_cast<std::uint64_t>(std::filesystem::file_size(dir / "plan.geojson"));
         }},
        {"gpkg", [&] {
           maps::write_plan_geodata(plan, s.world.georef, dir / "plan.gpkg", maps::GeodataFormat::gpkg);
           return static_cast<std::uint64_t>(std::filesystem::file_size(dir / "plan.gpkg"));
         }}};
    for (const auto& c : cases) {
      std::uint64_t bytes = 0;
      const double t = seconds_of([&] { bytes = c.write(); }, 3);
      std::printf("%-14s %6zu %9.1f %9.2f | %-8s %9.4f %9.2f %10.2f %12.3f\n", world.name.c_str(), plan.robots.size(),
                  plan.horizon, robot_hours, c.format, t, t / json_s, static_cast<double>(bytes) / 1e6,
                  static_cast<double>(bytes) / 1e6 / robot_hours);
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}
