// The schedule (prioritised SIPP; docs/performance.md, "The schedule"): its time and the makespan on the
// examples and the large world, and how both grow with the number of robots.
// Time is reported as a ratio to the search and auction of the same run;
// the makespan as a ratio to the auction's estimate, which ignores that
// robots get in each other's way (the price of avoiding collisions); and the
// same yards with Reeds-Shepp trucks against holonomic ones.
//
// Usage: itplan_bench_schedule EXAMPLES_DIR [LAYOUTS]: the cars' ratios
// also over LAYOUTS yards of other boxes and payloads (1: the one yard).
#include "Help.hpp"

#include "support/LargeWorld.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Run.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

using namespace itplan;

namespace {

// 200 m x 120 m with 40 random boxes; `robots` trucks on a lattice along the
// west and south edges; robots / 2 payloads between random points (at least 1).
// `kinematics` is the trucks' motion (the same yard and payloads either way).
scenario::Scenario yard(int robots, geometry::Kinematics kinematics = {}, std::uint64_t layout = 99) {
  scenario::Scenario s;
  const auto model = kinematics.model;
  s.name = (model == geometry::MotionModel::holonomic     ? "yard"
            : model == geometry::MotionModel::reeds_shepp ? "rsyard"
                                                          : "dbyard") +
           std::to_string(robots);
  s.world.bounds = {0, 0, 200, 120};
  s.world.default_terrain = "land";
  s.agent_types.push_back({"truck", {"land"}, geometry::BoxFootprint{2, 1}, 1.5, 1.0});
  s.agent_types.back().kinematics = kinematics;
  for (int i = 0; i < robots; ++i) {
    const bool west = i % 2 == 0;
    const double along = 6.0 + 7.0 * (i / 2);
    s.robots.push_back({"t" + std::to_string(i), "truck",
                        west ? geometry::Pose2{4, along, 0} : geometry::Pose2{along + 10, 4, 1.5708}});
  }
  core::Rng rng(layout);
  while (s.world.obstacles.size() < 40) {
    const double x = rng.uniform(20, 190), y = rng.uniform(20, 110), w = rng.uniform(3, 8), h = rng.uniform(3, 8);
    s.world.obstacles.push_back({{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}});
  }
  const auto free_point = [&]() {
    for (;;) {
      const geometry::Point2 p(rng.uniform(20, 195), rng.uniform(15, 115));
      bool clear = true;
      for (const auto& o : s.world.obstacles) {
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (const auto& v : o.polygon) {
          x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
        }
        clear = clear && !(p.x() > x0 - 3 && p.x() < x1 + 3 && p.y() > y0 - 3 && p.y() < y1 + 3);
      }
      if (clear) return p;
    }
  };
  for (int i = 0; i < std::max(1, robots / 2); ++i)
    s.tasks.push_back({"p" + std::to_string(i), free_point(), free_point(), 1.5});
  s.planner.prm.samples = 3000;
  return s;
}

struct Row {
  std::string name;
  int robots, tasks, solved;
  planner::PlanStats stats;
  double makespan, estimate;
};

// `time_limit_s` > 0: planned under a time limit that never runs out, so
// that every stop check reads the clock (SIPP checks at every expansion).
Row measure(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& spaces, double time_limit_s = 0.0) {
  planner::Planner planner(s, spaces, run::seed_for(s, std::nullopt));
  planner.build();
  const planner::PlanResult r = planner.plan({.time_limit_s = time_limit_s});
  Row row{s.name, static_cast<int>(s.robots.size()), static_cast<int>(s.tasks.size()), 0, r.stats, r.schedule.makespan,
          0};
  for (const auto& t : r.tasks) {
    row.solved += t.status == planner::Status::solved;
    if (t.status == planner::Status::solved) row.estimate = std::max(row.estimate, t.estimated_finish);
  }
  return row;
}

void print(const Row& r) {
  const auto& st = r.stats;
  const double plan = st.search_s + st.auction_s;
  std::printf("%-8s %6d %5d/%-3d %9.4f %9.4f %8.2f %8.2f %6ld %6ld %9ld   sched/plan %6.2f  makespan/estimate %5.3f\n",
              r.name.c_str(), r.robots, r.solved, r.tasks, st.schedule_s, plan, r.makespan, r.estimate,
              st.schedule.legs, st.schedule.give_ways, st.schedule.expansions, plan > 0 ? st.schedule_s / plan : 0.0,
              r.estimate > 0 ? r.makespan / r.estimate : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const std::string dir = argc > 1 ? argv[1] : "examples";
  std::printf("%-8s %6s %9s %9s %9s %8s %8s %6s %6s %9s\n", "world", "robots", "solved", "sched_s", "plan_s",
              "makespan", "estimate", "legs", "gives", "expanded");
  for (const char* name : {"river", "field", "lake", "harbour"}) {
    const auto loaded = io::load_scenario_file(dir + "/" + name + ".yaml");
    print(measure(loaded.scenario, loaded.free_spaces));
  }
  std::vector<Row> rows;
  const auto checked = [](const scenario::Scenario& s) {
    auto check = scenario::check_scenario(s);
    if (!check.ok()) {
      for (const auto& p : check.problems)
        std::printf("%s: %s: %s\n", s.name.c_str(), p.path.c_str(), p.message.c_str());
      std::exit(1);
    }
    return std::move(check.free_spaces);
  };
  {
    const scenario::Scenario s = bench::large_world(5000);
    print(measure(s, checked(s)));
  }
  for (const int robots : {2, 8, 32}) {
    const scenario::Scenario s = yard(robots);
    rows.push_back(measure(s, checked(s)));
    print(rows.back());
  }
  for (const auto& r : rows)
    std::printf("case yard_%d_robots: schedule time ratio to 2 robots %.2f, per leg %.2f, makespan/estimate %.3f\n",
                r.robots, r.stats.schedule_s / rows.front().stats.schedule_s,
                (r.stats.schedule_s / r.stats.schedule.legs) /
                    (rows.front().stats.schedule_s / rows.front().stats.schedule.legs),
                r.makespan / r.estimate);
  // The clock read at every SIPP expansion under a time limit: the 32-robot
  // yard with a limit that never runs out against none, best of three each, alternating.
  {
    const scenario::Scenario s = yard(32);
    const auto spaces = checked(s);
    double free_s = 1e300, limited_s = 1e300;
    long expansions = 0;
    for (int round = 0; round < 3; ++round) {
      free_s = std::min(free_s, measure(s, spaces).stats.schedule_s);
      const Row limited = measure(s, spaces, 1e5);
      limited_s = std::min(limited_s, limited.stats.schedule_s);
      expansions = limited.stats.schedule.expansions;
    }
    std::printf(
        "case yard_32_time_limit: schedule time with a 1e5 s limit / without %.3f (%ld expansions, %.0f ns "
        "each)\n",
        limited_s / free_s, expansions, 1e9 * limited_s / static_cast<double>(expansions));
  }
  // Cars: SIPP checks each step of a curve at its own time (tens a motion),
  // a holonomic truck one straight motion. Reeds-Shepp, and Dubins (forward
  // only, so the schedule has no roadmap distances to guide it).
  const int layouts = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  for (const auto model : {geometry::MotionModel::reeds_shepp, geometry::MotionModel::dubins})
    for (const int robots : {8, 32}) {
      const char* name = model == geometry::MotionModel::dubins ? "dubins" : "reeds_shepp";
      double sum = 0.0, worst = 0.0;
      for (int l = 0; l < layouts; ++l) {
        const std::uint64_t layout = 99 + static_cast<std::uint64_t>(l);
        const scenario::Scenario s = yard(robots, {model, 3.0}, layout);
        const Row car = measure(s, checked(s));
        Row plain;
        if (l == 0) {
          plain = *std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.robots == robots; });
        } else {
          const scenario::Scenario h = yard(robots, {}, layout);
          plain = measure(h, checked(h));
        }
        const double ratio = car.stats.schedule_s / plain.stats.schedule_s;
        sum += ratio, worst = std::max(worst, ratio);
        if (l > 0) continue;
        print(car);
        std::printf(
            "case yard_%d_%s: schedule time ratio to holonomic trucks %.2f, per leg %.2f, makespan/estimate "
            "%.3f\n",
            robots, name, ratio,
            (car.stats.schedule_s / car.stats.schedule.legs) / (plain.stats.schedule_s / plain.stats.schedule.legs),
            car.makespan / car.estimate);
      }
      if (layouts > 1)
        std::printf(
            "case yard_%d_%s_layouts: schedule time ratio to holonomic trucks over %d layouts: mean %.2f, "
            "worst %.2f\n",
            robots, name, layouts, sum / layouts, worst);
    }
  return 0;
}
