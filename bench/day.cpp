// A working day of the online session (docs/performance.md, "A day"): one
// fleet fed a Poisson stream of payloads for hours, as an operator runs it
// (issue 46: 50 robots, 960 payloads at 2 a minute, 8 hours). Each payload
// is added to the session at its release. Prints per hour of the clock the
// replannings' median, 99th percentile and worst wall time and the
// process's resident memory at the hour's end, then the last hour's median
// and memory over the first hour's: a session that never forgets its past
// slows down and grows as the day goes on.
//
// Usage: itplan_bench_day [--robots 50] [--payloads 960] [--rate 2 (a minute)]
//                         [--seed S] [--layout SEED (default 15)]
//                         [--world archipelago|river] [--faults PER_HOUR]
//                         [--out FILE.csv]
// --faults: that many faults an hour told the session as they happen, at
// random times (seeded), in turn a robot down for 30 to 300 s, a robot
// reported 10 s late, and a dock closed for 15 minutes; their replannings
// count with the arrivals'.
// The river is another family: a 500 m river winding north between banks of
// obstacles, six docks on each bank (tests/support/LargeWorld.hpp), a
// seventh of the robots boats and the rest trucks, half on each bank.
#include "Help.hpp"
#include "Memory.hpp"

#include "support/FleetWorld.hpp"
#include "support/LargeWorld.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/Session.hpp>
#include <itplan/run/Simulation.hpp>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace itplan;

namespace {

// Bytes the heap holds in use (glibc), beside what is resident: the rest is
// freed memory the allocator keeps.
double heap_mb() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);  // small blocks and mapped ones
}

// What the session is told at `time`: kind 0 a breakdown, 1 a late report, 2 a closure.
struct Fault {
  double time = 0.0;
  int kind = 0;
};

struct Hour {
  int hour = 0;
  std::vector<double> ms;
  std::vector<double> fault_ms;                                 // of them, the faults' (--faults)
  double search_ms = 0.0, auction_ms = 0.0, schedule_ms = 0.0;  // summed over its replannings
  long replanned = 0, expansions = 0;                           // the same
  double resident_mb = 0.0, heap_mb = 0.0, roadmap_mb = 0.0;    // at the hour's end
  int delivered = 0;                                            // tasks planned to be delivered by the hour's end
};

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  int robots = 50, payloads = 960;
  double rate = 2.0, faults_per_hour = 0.0;
  std::uint64_t seed = 1, layout = 15;
  std::string out, family = "archipelago";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    const char* value = argv[i + 1];
    if (option == "--robots")
      robots = std::stoi(value);
    else if (option == "--payloads")
      payloads = std::stoi(value);
    else if (option == "--rate")
      rate = std::stod(value);
    else if (option == "--seed")
      seed = std::stoull(value);
    else if (option == "--layout")
      layout = std::stoull(value);
    else if (option == "--out")
      out = value;
    else if (option == "--world")
      family = value;
    else if (option == "--faults")
      faults_per_hour = std::stod(value);
    else {
      std::fprintf(stderr,
                   "usage: itplan_bench_day [--robots N] [--payloads N] [--rate PER_MIN] [--seed S] "
                   "[--layout SEED] [--world archipelago|river] [--faults PER_HOUR] [--out FILE.csv]\n");
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "itplan_bench_day: %s needs a value\n", argv[argc - 1]);
    return 2;
  }
  if (family != "archipelago" && family != "river") {
    std::fprintf(stderr, "itplan_bench_day: --world: expected archipelago or river, found '%s'\n", family.c_str());
    return 2;
  }
  const int boats = std::max(1, robots / 7), trucks_per_bank = std::max(1, (robots - boats) / 2);
  scenario::Scenario world = family == "river"
                                 ? bench::large_world(2500, {.trucks_per_bank = trucks_per_bank,
                                                             .boats = robots - 2 * trucks_per_bank,
                                                             .tasks = 1,
                                                             .docks_per_bank = 6})
                                 : bench::fleet_world({.robots = robots, .payloads = 1, .layout_seed = layout});
  world.tasks.clear();
  planner::Planner planner(world, 7);
  planner.build();
  std::vector<scenario::Task> tasks = run::poisson_stream(planner, rate, payloads, seed);
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const scenario::Task& a, const scenario::Task& b) { return a.release < b.release; });
  const double base_mb = bench::resident_mib();
  core::Rng rng(seed + 1000);
  std::vector<Fault> faults;
  const double stream_end_time = tasks.empty() ? 0.0 : tasks.back().release;
  const long fault_count = std::lround(faults_per_hour * stream_end_time / 3600.0);
  for (long k = 0; k < fault_count; ++k) faults.push_back({rng.uniform(0.0, stream_end_time), static_cast<int>(k % 3)});
  std::sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) { return a.time < b.time; });
  long told = 0, refused = 0;

  std::vector<Hour> hours;
  const auto t0 = std::chrono::steady_clock::now();
  {
    planner::Session session(planner);
    std::size_t next_fault = 0;
    const int fleet = static_cast<int>(world.robots.size()),
              docks = static_cast<int>(planner.scenario().placements.size());
    // Tells the session one fault; false when it refuses (a robot down already, a pose it no longer holds).
    const auto tell = [&](const Fault& f) {
      try {
        const int robot = static_cast<int>(rng.below(static_cast<std::uint64_t>(fleet)));
        if (f.kind == 0 && !session.down()[robot])
          session.robot_down(robot, f.time, f.time + rng.uniform(30.0, 300.0));
        else if (f.kind == 1 && f.time >= 10.0)
          session.report(robot, f.time, session.plan().schedule.robots[robot].at(f.time - 10.0));
        else if (f.kind == 2 && docks > 0)
          session.close(static_cast<int>(rng.below(static_cast<std::uint64_t>(docks))), f.time, f.time + 900.0);
        else
          return false;
        return true;
      } catch (const UsageError&) {
        return false;
      }
    };
    for (const auto& task : tasks) {
      const int hour = static_cast<int>(task.release / 3600.0);
      while (static_cast<int>(hours.size()) <= hour) hours.push_back({.hour = static_cast<int>(hours.size())});
      for (; next_fault < faults.size() && faults[next_fault].time <= task.release; ++next_fault) {
        const Fault& f = faults[next_fault];
        if (f.time < session.clock()) continue;
        const auto a = std::chrono::steady_clock::now();
        const bool taken = tell(f);
        (taken ? told : refused) += 1;
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
        Hour& h = hours[static_cast<std::size_t>(f.time / 3600.0)];
        if (taken) h.ms.push_back(ms), h.fault_ms.push_back(ms);
      }
      const auto a = std::chrono::steady_clock::now();
      const auto& plan = session.add({task}, task.release);
      hours[hour].ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
      const planner::Replanning& r = session.replannings().back();
      hours[hour].search_ms += r.search_s * 1e3;
      hours[hour].auction_ms += r.auction_s * 1e3;
      hours[hour].schedule_ms += r.schedule_s * 1e3;
      hours[hour].replanned += r.replanned;
      hours[hour].expansions += r.schedule_expansions;
      hours[hour].resident_mb = bench::resident_mib();
      hours[hour].heap_mb = heap_mb();
      hours[hour].roadmap_mb = static_cast<double>(planner.roadmap().memory_bytes()) / (1024.0 * 1024.0);
      hours[hour].delivered = 0;
      for (const auto& e : plan.schedule.events)
        hours[hour].delivered += e.kind == schedule::EventKind::dropoff && e.time < (hour + 1) * 3600.0;
    }
    session.finish();
    std::size_t points = 0;
    for (const auto& t : session.plan().schedule.robots) points += t.points().size();
    std::printf("# the day's history: %zu trajectory points, %zu events; the roadmap %zu vertices, %zu edges\n", points,
                session.plan().schedule.events.size(), session.plan().stats.roadmap_vertices,
                session.plan().stats.roadmap_edges);
    if (!faults.empty()) {
      long delivered = 0;
      for (const auto& e : session.plan().schedule.events) delivered += e.kind == schedule::EventKind::dropoff;
      std::printf(
          "# faults told: %ld (%ld the session refused: a robot down already, a pose it no longer holds); "
          "%ld of %zu payloads delivered\n",
          told, refused, delivered, tasks.size());
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const char* header =
      "hour,replannings,median_ms,p99_ms,worst_ms,mean_search_ms,mean_auction_ms,mean_schedule_ms,mean_other_ms,"
      "mean_tasks_planned,mean_expansions,resident_mb,heap_mb,roadmap_mb,delivered,faults,fault_median_ms,"
      "fault_worst_ms";
  std::printf("%s\n", header);
  std::ofstream csv;
  if (!out.empty()) csv.open(out), csv << header << '\n';
  for (const auto& h : hours) {
    if (h.ms.empty()) continue;
    char line[320];
    const double n = static_cast<double>(h.ms.size());
    double total = 0.0;
    for (const double ms : h.ms) total += ms;
    const bool faulted = !h.fault_ms.empty();
    std::snprintf(line, sizeof line,
                  "%d,%zu,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.1f,%.0f,%.0f,%.1f,%.1f,%d,%zu,%.2f,%.2f", h.hour,
                  h.ms.size(), run::quantile(h.ms, 0.5), run::quantile(h.ms, 0.99),
                  *std::max_element(h.ms.begin(), h.ms.end()), h.search_ms / n, h.auction_ms / n, h.schedule_ms / n,
                  (total - h.search_ms - h.auction_ms - h.schedule_ms) / n, static_cast<double>(h.replanned) / n,
                  static_cast<double>(h.expansions) / n, h.resident_mb, h.heap_mb, h.roadmap_mb, h.delivered,
                  h.fault_ms.size(), faulted ? run::quantile(h.fault_ms, 0.5) : 0.0,
                  faulted ? *std::max_element(h.fault_ms.begin(), h.fault_ms.end()) : 0.0);
    std::printf("%s\n", line);
    if (csv) csv << line << '\n';
  }
  // The last hour's payloads may stop part-way through it: compared are
  // the hours the stream covers from end to end.
  std::vector<const Hour*> full;
  const double stream_end = tasks.empty() ? 0.0 : tasks.back().release;
  for (const auto& h : hours)
    if (!h.ms.empty() && (h.hour + 1) * 3600.0 <= stream_end) full.push_back(&h);
  if (full.size() >= 2) {
    const Hour& first = *full.front();
    const Hour& last = *full.back();
    std::printf(
        "# last full hour (%d) / first: median %.2f, memory %.2f (above the %.0f MB of the built planner: %.2f); "
        "%zu payloads, %.1f s of wall time\n",
        last.hour, run::quantile(last.ms, 0.5) / run::quantile(first.ms, 0.5), last.resident_mb / first.resident_mb,
        base_mb, (last.resident_mb - base_mb) / std::max(1.0, first.resident_mb - base_mb), tasks.size(), wall);
  }
  return 0;
}
