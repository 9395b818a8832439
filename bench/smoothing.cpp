// Path smoothing measured (docs/performance.md, "Path smoothing"): each subtask's time against a bound, the
// shortest path a disc of the footprint's inscribed radius could take from
// the subtask's first point to its last at the type's speed (turning
// ignored; also with the net turn as a second bound), before smoothing and
// after, on the examples and on generated
// worlds unlike them; and what smoothing adds to planning time, both plans
// run in this process on the same seed.
//
//   build/bench/itplan_bench_smoothing [examples [DIR]]
//
// With DIR, the generated worlds are also written there as scenarios.
//
// The bound's path is found by Theta* (Nash et al. 2007) on a 0.25 m grid of
// the disc's valid centres, every line checked exactly (a disc sweeps a
// capsule: geometry::FreeSpace). Theta*'s paths are valid, so the bound is
// at most a little longer than the true shortest path (taut any-angle paths
// on such a grid are within about 1% of it): the ratios below err, by that
// little, in smoothing's favour.
#include "Help.hpp"

#include "support/PlacementWorlds.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace itplan;
using geometry::Point2;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double inscribed_radius(const geometry::Footprint& f) {
  if (const auto* b = std::get_if<geometry::BoxFootprint>(&f)) return 0.5 * std::min(b->length, b->width);
  if (const auto* c = std::get_if<geometry::CircleFootprint>(&f)) return c->radius;
  const auto& p = std::get<geometry::PolygonFootprint>(f).points;
  double r = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 a = p[i], b = p[(i + 1) % p.size()];
    const Point2 e = (b - a).normalized();
    r = std::min(r, std::abs(e.x() * a.y() - e.y() * a.x()));  // the origin's distance to the edge's line
  }
  return r;
}

// Theta* from a to b for a disc on the type's terrain; the length, or -1.
class DiscPaths {
 public:
  DiscPaths(const geometry::World& world, const geometry::AgentType& type, double cell)
      : space_(world, disc_of(type)), cell_(cell), b_(world.bounds) {
    nx_ = static_cast<int>((b_.xmax - b_.xmin) / cell_), ny_ = static_cast<int>((b_.ymax - b_.ymin) / cell_);
    ok_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) ok_[j * nx_ + i] = space_.is_valid({centre(i, j).x(), centre(i, j).y(), 0.0});
  }

  double length(const Point2& a, const Point2& b) const {
    if (sees(a, b)) return (b - a).norm();
    const int n = nx_ * ny_;
    // Nodes: grid cells, then a (n) and b (n + 1).
    std::vector<double> g(n + 2, 1e300);
    std::vector<int> parent(n + 2, -1);
    std::vector<char> closed(n + 2, 0);
    const auto at = [&](int v) { return v == n ? a : v == n + 1 ? b : centre(v % nx_, v / nx_); };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    g[n] = 0, parent[n] = n;
    open.push({(b - a).norm(), n});
    while (!open.empty()) {
      const auto [f, v] = open.top();
      open.pop();
      if (closed[v]) continue;
      closed[v] = 1;
      if (v == n + 1) return g[v];
      const Point2 p = at(v);
      std::vector<int> next;
      if (sees(p, b)) next.push_back(n + 1);
      const int ci = static_cast<int>((p.x() - b_.xmin) / cell_), cj = static_cast<int>((p.y() - b_.ymin) / cell_);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int i = ci + di, j = cj + dj;
          if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || !ok_[j * nx_ + i] || (j * nx_ + i) == v) continue;
          if (!sees(p, centre(i, j))) continue;
          next.push_back(j * nx_ + i);
        }
      for (const int u : next) {
        if (closed[u]) continue;
        const Point2 q = at(u);
        // Theta*: straight from the parent where it sees u.
        const int pa = parent[v];
        double cost = g[v] + (q - p).norm();
        int via = v;
        if (pa != v && sees(at(pa), q) && g[pa] + (q - at(pa)).norm() < cost)
          cost = g[pa] + (q - at(pa)).norm(), via = pa;
        if (cost < g[u]) {
          g[u] = cost, parent[u] = via;
          open.push({cost + (b - q).norm(), u});
        }
      }
    }
    return -1.0;
  }

 private:
  static geometry::AgentType disc_of(const geometry::AgentType& type) {
    geometry::AgentType d = type;
    d.footprint = geometry::CircleFootprint{inscribed_radius(type.footprint)};
    d.kinematics = {};
    return d;
  }
  Point2 centre(int i, int j) const { return {b_.xmin + (i + 0.5) * cell_, b_.ymin + (j + 0.5) * cell_}; }
  bool sees(const Point2& p, const Point2& q) const {
    return space_.is_motion_valid({p.x(), p.y(), 0.0}, {q.x(), q.y(), 0.0}, 0.05);
  }

  geometry::FreeSpace space_;
  double cell_;
  geometry::Bounds b_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> ok_;
};

// A yard of random boxes; one truck carries a payload corner to corner.
std::string yard(std::uint64_t seed) {
  core::Rng rng(seed);
  std::ostringstream s;
  s << "version: 1\nname: yard" << seed
    << "\nworld:\n  bounds: [0, 0, 80, 60]\n  default_terrain: land\n  obstacles:\n";
  for (int k = 0; k < 22; ++k) {
    const double x = rng.uniform(10, 68), y = rng.uniform(6, 50), w = rng.uniform(2, 7), h = rng.uniform(2, 7);
    s << "    - polygon: " << bench::polygon({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}) << "\n";
  }
  s << "agent_types:\n  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}\n"
    << "robots:\n  - {name: t1, type: truck, start: [3, 3, 0]}\n  - {name: t2, type: truck, start: [77, 57, 3.14]}\n"
    << "tasks:\n  - {name: a, start: [4, 4], goal: [76, 56]}\n  - {name: b, start: [76, 4], goal: [4, 56]}\n"
    << "planner: {samples: 500, k: 10}\n";
  return s.str();
}

// Walls across a hall, each with a gap at a random height: a zig-zag.
std::string walls(std::uint64_t seed) {
  core::Rng rng(seed);
  std::ostringstream s;
  s << "version: 1\nname: walls" << seed
    << "\nworld:\n  bounds: [0, 0, 90, 40]\n  default_terrain: land\n  obstacles:\n";
  for (int k = 1; k <= 4; ++k) {
    const double x = 18.0 * k, gap = rng.uniform(6, 34);
    s << "    - polygon: " << bench::polygon({{x, 0}, {x + 1, 0}, {x + 1, gap - 2}, {x, gap - 2}}) << "\n"
      << "    - polygon: " << bench::polygon({{x, gap + 2}, {x + 1, gap + 2}, {x + 1, 40}, {x, 40}}) << "\n";
  }
  s << "agent_types:\n  cart: {terrain: [land], footprint: {circle: 0.6}, speed: 1.0}\n"
    << "robots:\n  - {name: c1, type: cart, start: [4, 20, 0]}\n"
    << "tasks:\n  - {name: across, start: [5, 20], goal: [86, 20]}\n"
    << "planner: {samples: 600, k: 12}\n";
  return s.str();
}

// A river with a bend and islands of rock; docks on both banks.
std::string bend(std::uint64_t seed) {
  core::Rng rng(seed);
  const double y0 = rng.uniform(22, 38);
  std::ostringstream s;
  s << "version: 1\nname: bend" << seed << "\nworld:\n  bounds: [0, 0, 100, 60]\n  default_terrain: land\n  terrain:\n"
    << "    - kind: water\n      polygon: [[44, 0], [56, 0], [62, 30], [56, 60], [44, 60], [50, 30]]\n  obstacles:\n";
  for (int k = 0; k < 6; ++k) {
    const double x = rng.uniform(8, 36), y = rng.uniform(5, 50);
    s << "    - polygon: " << bench::polygon({{x, y}, {x + 4, y}, {x + 4, y + 4}, {x, y + 4}}) << "\n";
  }
  s << bench::kTeam << "robots:\n  - {name: t1, type: truck, start: [4, 10, 0]}\n"
    << "  - {name: t2, type: truck, start: [94, 50, 3.14159]}\n  - {name: b1, type: boat, start: [51, 52, -1.5708]}\n"
    << "placements:\n  - {template: dock, pose: [" << 50 - (y0 > 30 ? (y0 - 30) * 0.2 : (30 - y0) * 0.2) << ", " << y0
    << ", 0]}\n  - {template: dock, pose: [" << 62 - std::abs(y0 - 30) * 0.2 << ", " << y0 << ", 3.14159]}\n"
    << "tasks:\n  - {name: p, start: [3, 50], goal: [97, 8]}\n";
  return s.str();
}

struct Sample {
  std::string world;
  double bound;          // seconds
  double before, after;  // subtask time over the bound
  double turning_bound;  // the bound, or the net turn at the type's angular speed if longer
  double after_turning;  // smoothed time over turning_bound
};

struct Run {
  planner::PlanResult result;
  double planning_s;
};

Run plan(const io::LoadedScenario& loaded, bool smoothing, std::uint64_t seed) {
  scenario::Scenario s = loaded.scenario;
  s.planner.smoothing = smoothing;
  planner::Planner p(std::move(s), loaded.free_spaces, seed);
  p.build();
  const auto t0 = std::chrono::steady_clock::now();
  Run r{p.plan(), 0.0};
  r.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  const std::string examples = argc > 1 ? argv[1] : "examples";
  std::vector<std::pair<std::string, std::string>> worlds;
  for (const char* name : {"river", "field", "lake", "harbour", "tutorial"})
    worlds.emplace_back(name, read(examples + "/" + name + ".yaml"));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) worlds.emplace_back("yard" + std::to_string(seed), yard(seed));
  for (std::uint64_t seed = 1; seed <= 2; ++seed) worlds.emplace_back("walls" + std::to_string(seed), walls(seed));
  for (std::uint64_t seed = 1; seed <= 2; ++seed) worlds.emplace_back("bend" + std::to_string(seed), bend(seed));

  if (argc > 2)
    for (const auto& [name, text] : worlds) std::ofstream(std::string(argv[2]) + "/" + name + ".yaml") << text;
  std::vector<Sample> samples;
  double plain_s = 0.0, smooth_s = 0.0, smoothing_only_s = 0.0;
  std::printf("%-10s %4s  %-6s %9s %9s %9s %7s %7s\n", "world", "seed", "type", "bound_s", "raw_s", "smooth_s", "raw/b",
              "smooth/b");
  for (const auto& [name, text] : worlds) {
    io::LoadedScenario loaded;
    try {
      loaded = io::load_scenario_text(text, name + ".yaml");
    } catch (const io::InputError& e) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
      return 2;
    }
    std::vector<DiscPaths> bounds;
    for (const auto& t : loaded.scenario.agent_types) bounds.emplace_back(loaded.scenario.world, t, 0.25);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Run raw = plan(loaded, false, seed), smooth = plan(loaded, true, seed);
      plain_s += raw.planning_s, smooth_s += smooth.planning_s, smoothing_only_s += smooth.result.stats.smoothing_s;
      for (std::size_t t = 0; t < smooth.result.tasks.size(); ++t) {
        const auto& a = raw.result.tasks[t];
        const auto& b = smooth.result.tasks[t];
        if (a.status != planner::Status::solved || b.status != planner::Status::solved) continue;
        if (a.subtasks.size() != b.subtasks.size()) continue;  // another flow: not comparable subtask by subtask
        for (std::size_t k = 0; k < b.subtasks.size(); ++k) {
          const auto& sub = b.subtasks[k];
          const auto& type = loaded.scenario.agent_types[static_cast<std::size_t>(sub.type)];
          const Point2 from = sub.path.front().position(), to = sub.path.back().position();
          const double length = bounds[static_cast<std::size_t>(sub.type)].length(from, to);
          if (length < 1.0) continue;  // a step off a dock: no path to compare
          const double bound = length / type.speed;
          // No motion turns faster than angular_speed, so the net turn is a bound too.
          const double net_turn = std::abs(geometry::angle_difference(sub.path.front().theta, sub.path.back().theta));
          const double turning_bound = std::max(bound, net_turn / type.angular_speed);
          samples.push_back({name, bound, a.subtasks[k].duration / bound, sub.duration / bound, turning_bound,
                             sub.duration / turning_bound});
          std::printf("%-10s %4llu  %-6s %9.2f %9.2f %9.2f %7.3f %7.3f\n", name.c_str(),
                      static_cast<unsigned long long>(seed), type.name.c_str(), bound, a.subtasks[k].duration,
                      sub.duration, samples.back().before, samples.back().after);
        }
      }
    }
  }
  const auto summary = [&](const char* what, auto get, double least_bound = 0.0) {
    std::vector<double> v;
    for (const auto& s : samples)
      if (s.bound >= least_bound) v.push_back(get(s));
    std::sort(v.begin(), v.end());
    double mean = 0.0;
    for (const double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    const auto q = [&](double f) { return v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))]; };
    std::printf("%-9s over the bound: mean %.4f, median %.4f, p90 %.4f, max %.4f (min %.4f; %zu subtasks)\n", what,
                mean, q(0.5), q(0.9), v.back(), v.front(), v.size());
  };
  std::printf("\n");
  summary("raw", [](const Sample& s) { return s.before; });
  summary("smoothed", [](const Sample& s) { return s.after; });
  // Short hops between docks are mostly turning, which the bound leaves out.
  summary(
      "raw >=10s", [](const Sample& s) { return s.before; }, 10.0);
  summary(
      "smth >=10s", [](const Sample& s) { return s.after; }, 10.0);
  summary("smth turn", [](const Sample& s) { return s.after_turning; });
  std::printf(
      "planning time (search, auction, smoothing, schedule): %.3f s smoothed against %.3f s raw, ratio %.3f; "
      "smoothing itself %.4f s (%.1f%% of the raw planning time)\n",
      smooth_s, plain_s, smooth_s / plain_s, smoothing_only_s, 100.0 * smoothing_only_s / plain_s);
  return 0;
}
