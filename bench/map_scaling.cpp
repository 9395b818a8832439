// Real sizes (docs/performance.md): worlds whose shoreline has 10^3 to 10^5 vertices,
// generated (a detailed coast, always) and imported from the NYC borough
// boundaries (when python3-geopandas ships them). For each: import, loading
// (YAML and checks), free-space construction per agent type, pose validity,
// shoreline extraction and automatic placement of two piers. Each stage is
// also given per vertex, as a ratio to the smallest world's, so that linear
// stages read about 1.
//
//   build/bench/itplan_bench_map_scaling [examples]
#include "Help.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/maps/MapImport.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/placement/Shoreline.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace itplan;
using Clock = std::chrono::steady_clock;

double seconds(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Trucks on land, ferries on the water, a pier between them; one task across.
std::string team() {
  std::ostringstream s;
  s << "agent_types:\n  truck: {terrain: [land], footprint: {box: [10, 4]}, speed: 10, angular_speed: 0.5}\n"
    << "  ferry: {terrain: [water], footprint: {box: [30, 10]}, speed: 8, angular_speed: 0.2}\n"
    << "templates:\n  pier:\n    handoff_cost: 60\n    participants:\n"
    << "      - {type: truck, start: [-40, 0, 0], goal: [-6, 0, 0]}\n"
    << "      - {type: ferry, start: [60, 0, 3.14159], goal: [16, 0, 3.14159]}\n"
    << "placements:\n  - {template: pier, auto: {count: 2, between: [land, water]}}\n"
    << "planner: {samples: 600, k: 10, template_samples: 60, resolution: 1.0}\n";
  return s.str();
}

// A bay 2 km wide: land in the north and south, water between, each coast a
// polyline of n/2 points with detail down to a few metres.
std::string generated_coast(long n) {
  core::Rng rng(42);
  double phase[6];
  for (double& p : phase) p = rng.uniform(0.0, 2 * std::numbers::pi);
  auto coast = [&](double x, double base, int side) {
    double y = base;
    for (int k = 0; k < 3; ++k)
      y += side * (60.0 / (k + 1)) * std::sin(x / (300.0 / (k + 1)) + phase[k + 3 * (side > 0)]);
    return y + side * 2.0 * std::sin(x / 3.0) + side * 0.5 * std::sin(x / 0.7);
  };
  const long half = n / 2;
  std::ostringstream s;
  s.precision(10);
  s << "version: 1\nname: coast-" << n << "\nworld:\n  bounds: [0, 0, 2000, 1000]\n  default_terrain: land\n"
    << "  terrain:\n    - kind: water\n      polygon: [";
  for (long i = 0; i < half; ++i) {
    const double x = 2000.0 * static_cast<double>(i) / static_cast<double>(half - 1);
    s << (i ? ", " : "") << "[" << x << ", " << coast(x, 350, -1) << "]";
  }
  for (long i = half - 1; i >= 0; --i) {
    const double x = 2000.0 * static_cast<double>(i) / static_cast<double>(half - 1);
    s << ", [" << x << ", " << coast(x, 650, 1) << "]";
  }
  s << "]\n  obstacles: []\n" << team();
  s << "robots:\n  - {name: t1, type: truck, start: [200, 100, 0]}\n  - {name: t2, type: truck, start: [1800, 900, "
       "0]}\n"
    << "  - {name: f1, type: ferry, start: [1000, 500, 0]}\n"
    << "tasks:\n  - {name: cargo, start: [300, 100], goal: [1700, 900], radius: 5}\n";
  return s.str();
}

long world_vertices(const geometry::World& w) {
  long n = 0;
  for (const auto& r : w.terrain) {
    n += static_cast<long>(r.polygon.size());
    for (const auto& h : r.holes) n += static_cast<long>(h.size());
  }
  for (const auto& o : w.obstacles) n += static_cast<long>(o.polygon.size());
  return n;
}

struct Row {
  std::string name;
  long vertices = 0;
  double import_s = NAN, load_s = 0, free_space_s = 0, pose_us = 0, shoreline_s = 0, placement_s = 0;
  double shore_m = 0;
  bool placed = false;
};

Row measure(const std::string& name, const std::string& text, double import_s) {
  Row row;
  row.name = name;
  row.import_s = import_s;
  io::LoadedScenario loaded;
  row.load_s = seconds([&] { loaded = io::load_scenario_text(text, name + ".yaml"); });
  const auto& s = loaded.scenario;
  row.vertices = world_vertices(s.world);
  std::vector<geometry::FreeSpace> spaces;
  row.free_space_s = seconds([&] {
    for (const auto& type : s.agent_types) spaces.emplace_back(s.world, type);
  });
  core::Rng rng(7);
  constexpr int kPoses = 200000;
  std::vector<geometry::Pose2> poses;
  for (int i = 0; i < kPoses; ++i)
    poses.push_back({rng.uniform(s.world.bounds.xmin, s.world.bounds.xmax),
                     rng.uniform(s.world.bounds.ymin, s.world.bounds.ymax), rng.uniform(-3.14, 3.14)});
  long valid = 0;
  row.pose_us = seconds([&] {
                  for (const auto& p : poses) valid += spaces[static_cast<std::size_t>(valid % 2)].is_valid(p);
                }) /
                kPoses * 1e6;
  row.shoreline_s = seconds([&] {
    for (const auto& line : placement::extract_shorelines(s.world, "land", "water")) row.shore_m += line.length();
  });
  try {
    placement::PlacementReport report;
    row.placement_s = seconds([&] { report = placement::place_templates(s, spaces, 1); });
    row.placed = report.status == planner::Status::solved;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
  }
  return row;
}

// The imported NYC world with the team, a truck on each side and a task across.
std::string nyc_scenario(const maps::ImportedMap& map) {
  const auto& b = map.world.bounds;
  // Starts and task ends on land, found along the diagonal.
  std::vector<geometry::Point2> land;
  for (int i = 1; i < 400 && land.size() < 40; ++i) {
    const geometry::Point2 p(b.width() * i / 400.0, b.height() * i / 400.0);
    bool inland = true;
    for (double dx : {-15.0, -7.5, 0.0, 7.5, 15.0})
      for (double dy : {-15.0, -7.5, 0.0, 7.5, 15.0})
        inland = inland && map.world.kind_at(p + geometry::Point2(dx, dy)) == "land";
    if (inland) land.push_back(p);
  }
  const geometry::Point2 a = land.front(), z = land.back();
  std::ostringstream s;
  s.precision(10);
  s << "version: 1\nname: " << map.name << "\n" << io::world_yaml(map.world) << team();
  s << "robots:\n  - {name: t1, type: truck, start: [" << a.x() << ", " << a.y() << ", 0]}\n"
    << "  - {name: t2, type: truck, start: [" << z.x() << ", " << z.y() << ", 0]}\n";
  // A ferry in the first open water along the diagonal.
  for (int i = 1; i < 400; ++i) {
    const geometry::Point2 p(b.width() * i / 400.0, b.height() * (400 - i) / 400.0);
    bool open = true;
    for (double dx : {-40.0, 0.0, 40.0})
      for (double dy : {-40.0, 0.0, 40.0}) open = open && map.world.kind_at(p + geometry::Point2(dx, dy)) == "water";
    if (open) {
      s << "  - {name: f1, type: ferry, start: [" << p.x() << ", " << p.y() << ", 0]}\n";
      break;
    }
  }
  s << "tasks:\n  - {name: cargo, start: [" << a.x() + 5 << ", " << a.y() << "], goal: [" << z.x() - 5 << ", " << z.y()
    << "], radius: 5}\n";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  std::vector<Row> rows;
  for (const long n : {1000L, 10000L, 99000L}) rows.push_back(measure("coast, generated", generated_coast(n), NAN));
  const std::string zip = "/usr/lib/python3/dist-packages/geopandas/datasets/nybb_16a.zip";
  if (std::filesystem::exists(zip)) {
    struct Cut {
      const char* name;
      bool box;
      double simplify;
    };
    for (const Cut& cut : {Cut{"NYC, East River box", true, 0.0}, Cut{"NYC, all, simplified 5 m", false, 5.0},
                           Cut{"NYC, all", false, 0.0}}) {
      maps::MapImportOptions o;
      o.source = "/vsizip/" + zip;
      if (cut.box) o.bbox = std::array<double, 4>{985000, 195000, 1000000, 210000};
      o.simplify = cut.simplify;
      maps::ImportedMap map;
      const double t = seconds([&] { map = maps::import_map(o); });
      rows.push_back(measure(cut.name, nyc_scenario(map), t));
    }
  } else {
    std::printf("(%s not installed: the NYC rows are left out)\n\n", zip.c_str());
  }
  std::printf(
      "| world | vertices | shore km | import s | load s | free space s | pose check µs | shoreline s | placement s "
      "| per vertex vs first: load, free space, shoreline |\n|---|---|---|---|---|---|---|---|---|---|\n");
  const Row& first = rows.front();
  for (const Row& r : rows) {
    const double k = static_cast<double>(first.vertices) / static_cast<double>(r.vertices);
    char import_s[16] = "-";
    if (!std::isnan(r.import_s)) std::snprintf(import_s, sizeof import_s, "%.3f", r.import_s);
    std::printf("| %s | %ld | %.1f | %s | %.3f | %.3f | %.3f | %.3f | %.3f%s | %.2f, %.2f, %.2f |\n", r.name.c_str(),
                r.vertices, r.shore_m / 1000, import_s, r.load_s, r.free_space_s, r.pose_us, r.shoreline_s,
                r.placement_s, r.placed ? "" : " (not placed)", r.load_s * k / first.load_s,
                r.free_space_s * k / first.free_space_s, r.shoreline_s * k / first.shoreline_s);
  }
  return 0;
}
