// Online operation (docs/performance.md, "Online"): the fleet archipelagos
// under Poisson streams of payloads at rising rates, as the lifelong pickup
// and delivery papers plot them (Ma et al., AAMAS 2017): throughput, service
// time and the replanning time per arrival against the rate, each beside the
// offline reference (the same tasks known at t = 0, releases kept) run in the
// same process. One planner is built per fleet and serves every rate.
//
// Usage: itplan_bench_online [--sizes 100,250] [--rates 2,5,10,20,40] [--payloads N (default 60)]
//                            [--window SECONDS] [--seed S] [--layout SEED (default 15)]
//                            [--improve N (candidates per replanning)]
//                            [--trace]     (each replanning to stderr)
//                            [--out DIR]   (DIR/online.csv, DIR/online.svg)
#include "Help.hpp"

#include "support/FleetWorld.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Simulation.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace itplan;

namespace {

struct Row {
  int robots = 0, payloads = 0, delivered = 0, offline_delivered = 0;
  double rate = 0;  // payloads per minute
  double throughput = 0, mean_service = 0, p95_service = 0, worst_service = 0;
  double p50_replan_ms = 0, p99_replan_ms = 0, worst_replan_ms = 0;
  double offline_mean_service = 0, ratio = 0, wall_s = 0;
};

const char* kHeader =
    "robots,payloads,rate_per_min,delivered,throughput_per_hour,mean_service_s,p95_service_s,worst_service_s,"
    "p50_replan_ms,p99_replan_ms,worst_replan_ms,offline_delivered,offline_mean_service_s,service_ratio,wall_s";

std::string csv_line(const Row& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d,%d,%.2f,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d,%.2f,%.4f,%.2f", r.robots,
                r.payloads, r.rate, r.delivered, r.throughput, r.mean_service, r.p95_service, r.worst_service,
                r.p50_replan_ms, r.p99_replan_ms, r.worst_replan_ms, r.offline_delivered, r.offline_mean_service,
                r.ratio, r.wall_s);
  return buf;
}

std::vector<double> numbers(const char* list) {
  std::vector<double> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stod(item));
  return out;
}

// The fleet world's payloads, released as a Poisson stream at `per_minute`.
std::vector<scenario::Task> stream(const scenario::Scenario& world, double per_minute, std::uint64_t seed) {
  core::Rng rng(core::derive_seed(seed, core::SeedStream::arrivals));
  std::vector<scenario::Task> tasks = world.tasks;
  double t = 0.0;
  for (auto& task : tasks) {
    t += -std::log(1.0 - rng.uniform01()) * 60.0 / per_minute;
    task.release = t;
  }
  return tasks;
}

// Mean service time (online and offline) and the replanning percentiles
// against the rate, one line per fleet size.
std::string plot(const std::vector<Row>& rows) {
  const double W = 900, H = 360, left = 70, top = 40, pw = 330, ph = 240, gap = 120;
  std::vector<int> sizes;
  for (const auto& r : rows)
    if (std::find(sizes.begin(), sizes.end(), r.robots) == sizes.end()) sizes.push_back(r.robots);
  double rate_hi = 0;
  for (const auto& r : rows) rate_hi = std::max(rate_hi, r.rate);
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  const char* colours[] = {"#4c72b0", "#dd8452", "#55a868", "#c44e52"};
  struct Line {
    double (*value)(const Row&);
    bool dashed;
  };
  const auto panel = [&](double x0, const char* title, const char* unit, const std::vector<Line>& lines) {
    double hi = 0;
    for (const auto& r : rows)
      for (const auto& l : lines) hi = std::max(hi, l.value(r));
    hi = hi > 0 ? hi * 1.1 : 1.0;
    const auto x = [&](double rate) { return x0 + pw * rate / rate_hi; };
    const auto y = [&](double v) { return top + ph - ph * v / hi; };
    o << "<text x='" << x0 << "' y='" << top - 15 << "' font-weight='bold'>" << title << "</text>\n"
      << "<line x1='" << x0 << "' y1='" << top + ph << "' x2='" << x0 + pw << "' y2='" << top + ph
      << "' stroke='black'/><line x1='" << x0 << "' y1='" << top << "' x2='" << x0 << "' y2='" << top + ph
      << "' stroke='black'/>\n";
    for (int k = 0; k <= 4; ++k) {
      const double v = hi * k / 4;
      char label[32];
      std::snprintf(label, sizeof label, "%.0f", v);
      o << "<line x1='" << x0 << "' y1='" << y(v) << "' x2='" << x0 + pw << "' y2='" << y(v)
        << "' stroke='#ddd'/><text x='" << x0 - 6 << "' y='" << y(v) + 4 << "' text-anchor='end'>" << label
        << "</text>\n";
    }
    for (const auto& r : rows)
      o << "<text x='" << x(r.rate) << "' y='" << top + ph + 16 << "' text-anchor='middle' font-size='10'>" << r.rate
        << "</text>\n";
    o << "<text x='" << x0 + pw / 2 << "' y='" << top + ph + 32 << "' text-anchor='middle'>payloads per minute</text>\n"
      << "<text x='" << x0 - 50 << "' y='" << top + ph / 2 << "' transform='rotate(-90 " << x0 - 50 << ' '
      << top + ph / 2 << ")' text-anchor='middle'>" << unit << "</text>\n";
    for (std::size_t s = 0; s < sizes.size(); ++s)
      for (const auto& l : lines) {
        o << "<polyline fill='none' stroke='" << colours[s % 4] << "' stroke-width='2'"
          << (l.dashed ? " stroke-dasharray='5,4'" : "") << " points='";
        for (const auto& r : rows)
          if (r.robots == sizes[s]) o << x(r.rate) << ',' << y(l.value(r)) << ' ';
        o << "'/>\n";
      }
  };
  panel(left, "mean service time (dashed: offline)", "seconds",
        {{[](const Row& r) { return r.mean_service; }, false},
         {[](const Row& r) { return r.offline_mean_service; }, true}});
  panel(left + pw + gap, "replanning per arrival (dashed: p50)", "ms, p99",
        {{[](const Row& r) { return r.p99_replan_ms; }, false}, {[](const Row& r) { return r.p50_replan_ms; }, true}});
  for (std::size_t s = 0; s < sizes.size(); ++s)
    o << "<rect x='" << left + 140 * s << "' y='" << H - 18 << "' width='12' height='12' fill='" << colours[s % 4]
      << "'/><text x='" << left + 140 * s + 16 << "' y='" << H - 8 << "'>" << sizes[s] << " robots</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  std::vector<double> sizes{100, 250}, rates{2, 5, 10, 20, 40};
  int payloads = 60;
  std::uint64_t seed = 1;
  std::optional<double> window;
  std::string out;
  std::uint64_t layout = 15;  // where the fleet world puts trucks, boats and payloads (FleetWorld.hpp)
  long improve = -1;          // the improvement loop's candidates per replanning; -1: the scenario's
  bool trace = false;         // each replanning to stderr: clock, tasks added and planned, milliseconds
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (option == "--trace") {
      trace = true;
      continue;
    }
    const char* value = i + 1 < argc ? argv[++i] : nullptr;
    if (value && option == "--sizes")
      sizes = numbers(value);
    else if (value && option == "--rates")
      rates = numbers(value);
    else if (value && option == "--payloads")
      payloads = std::stoi(value);
    else if (value && option == "--seed")
      seed = std::stoull(value);
    else if (value && option == "--window")
      window = std::stod(value);
    else if (value && option == "--out")
      out = value;
    else if (value && option == "--improve")
      improve = std::stol(value);
    else if (value && option == "--layout")
      layout = std::stoull(value);
    else {
      std::fprintf(stderr,
                   "usage: itplan_bench_online [--sizes 100,250] [--rates 2,5,10,20,40] [--payloads N] "
                   "[--window S] [--seed S] [--layout SEED] [--improve N] [--trace] [--out DIR]\n");
      return 2;
    }
  }
  std::printf("%s\n", kHeader);
  std::vector<Row> rows;
  for (const double size : sizes) {
    const int robots = static_cast<int>(size);
    scenario::Scenario world = bench::fleet_world({.robots = robots, .payloads = payloads, .layout_seed = layout});
    if (improve >= 0) world.planner.improvement_iterations = improve;
    planner::Planner planner(world, 7);
    planner.build();
    for (const double rate : rates) {
      const auto t0 = std::chrono::steady_clock::now();
      const run::Simulation sim = run::simulate(planner, stream(world, rate, seed), {.window = window});
      if (trace)
        for (const auto& p : sim.replannings)
          std::fprintf(stderr,
                       "%d robots, %.0f/min: t %.2f added %d planned %d %.2f ms (search %.2f, auction %.2f, schedule "
                       "%.2f ms, %ld expansions, %ld reorders)\n",
                       robots, rate, p.now, p.added, p.replanned, p.seconds * 1e3, p.search_s * 1e3, p.auction_s * 1e3,
                       p.schedule_s * 1e3, p.schedule_expansions, p.reorders);
      Row r;
      r.robots = robots, r.payloads = payloads, r.rate = rate;
      const auto& s = sim.summary;
      r.delivered = s.delivered, r.throughput = s.throughput_per_hour;
      r.mean_service = s.mean_service_s, r.p95_service = s.p95_service_s;
      r.p50_replan_ms = s.p50_replan_s * 1e3, r.p99_replan_ms = s.p99_replan_s * 1e3;
      for (const auto& row : sim.rows) {
        r.worst_service = std::max(r.worst_service, row.service_time);
        r.worst_replan_ms = std::max(r.worst_replan_ms, row.replan_s * 1e3);
      }
      r.offline_delivered = s.offline_delivered, r.offline_mean_service = s.offline_mean_service_s;
      r.ratio = s.service_ratio;
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s\n", csv_line(r).c_str());
      std::fflush(stdout);
      rows.push_back(r);
    }
  }
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    std::ofstream csv(std::filesystem::path(out) / "online.csv");
    csv << kHeader << '\n';
    for (const auto& r : rows) csv << csv_line(r) << '\n';
    std::ofstream(std::filesystem::path(out) / "online.svg") << plot(rows);
  }
  return 0;
}
