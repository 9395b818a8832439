// Fleets (docs/performance.md, "Fleets"): generated archipelagos of growing fleets, planned end to
// end (build, plan, schedule) by Interaction Templates and by the FFRob-style
// baseline. Each run is a child process, so its peak memory is its own.
// Prints one row per world and method, the makespan as a ratio to its proven
// lower bound and to the auction's estimate (which ignores that robots get in each other's way),
// the improvement loop's candidates and its gain (the first pass's makespan,
// which is the plan with the loop off, over the final one), and the
// baseline's time and makespan as ratios to IT's on the same world.
//
// Usage: itplan_bench_scale [--sizes 10x2,25x6,50x10,100x20,250x50,500x100,1000x200] [--method it|tmp|both]
//                           [--layout SEED]  (other islands' robots and payloads; default 15)
//                           [--insertion regret|order]  (the task tried next; default regret)
//                           [--out DIR]   (DIR/scale.csv, DIR/scale.svg, DIR/worlds/*.yaml)
//        itplan_bench_scale --replot DIR  (DIR/scale.svg again from DIR/scale.csv)
#include "Help.hpp"

#include "support/FleetWorld.hpp"

#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Run.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace itplan;

namespace {

struct Row {
  std::string world, method;
  int robots = 0, payloads = 0, solved = 0, unscheduled = 0;
  double build_s = 0, search_s = 0, auction_s = 0, schedule_s = 0, total_s = 0;
  double makespan = 0, estimate = 0, bound = 0;
  long legs = 0, give_ways = 0, reorders = 0;
  double peak_mib = 0;
  long iterations = 0, accepted = 0;  // the improvement loop's candidates, and those kept
  double first_pass = 0;              // the makespan before the loop: with it off
  double gain() const { return makespan > 0 && first_pass > 0 ? first_pass / makespan : 0.0; }
};

const char* kHeader =
    "world,method,robots,payloads,solved,unscheduled,build_s,search_s,auction_s,schedule_s,total_s,makespan,estimate,"
    "legs,give_ways,reorders,peak_mib,bound,iterations,accepted,makespan_first_pass";

std::string csv_line(const Row& r) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%s,%s,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%ld,%ld,%ld,%.1f,%.2f,%ld,%ld,%.2f",
                r.world.c_str(), r.method.c_str(), r.robots, r.payloads, r.solved, r.unscheduled, r.build_s, r.search_s,
                r.auction_s, r.schedule_s, r.total_s, r.makespan, r.estimate, r.legs, r.give_ways, r.reorders,
                r.peak_mib, r.bound, r.iterations, r.accepted, r.first_pass);
  return buf;
}

Row parse(const std::string& line) {
  Row r;
  std::stringstream in(line);
  std::string f;
  std::vector<std::string> v;
  while (std::getline(in, f, ',')) v.push_back(f);
  if (v.size() != 18 && v.size() != 21) return r;  // 18: written before the improvement's columns
  r.world = v[0], r.method = v[1];
  r.robots = std::stoi(v[2]), r.payloads = std::stoi(v[3]), r.solved = std::stoi(v[4]);
  r.unscheduled = std::stoi(v[5]);
  r.build_s = std::stod(v[6]), r.search_s = std::stod(v[7]), r.auction_s = std::stod(v[8]);
  r.schedule_s = std::stod(v[9]), r.total_s = std::stod(v[10]), r.makespan = std::stod(v[11]);
  r.estimate = std::stod(v[12]), r.legs = std::stol(v[13]), r.give_ways = std::stol(v[14]);
  r.reorders = std::stol(v[15]), r.peak_mib = std::stod(v[16]);
  r.bound = std::stod(v[17]);
  if (v.size() == 21) r.iterations = std::stol(v[18]), r.accepted = std::stol(v[19]), r.first_pass = std::stod(v[20]);
  return r;
}

Row run(const scenario::Scenario& s, planner::Method method) {
  const auto t0 = std::chrono::steady_clock::now();
  planner::Planner planner(s, run::seed_for(s, std::nullopt));
  planner.build();
  const planner::PlanResult result = planner.plan({.method = method});
  Row r;
  r.world = s.name;
  r.method = planner::to_string(method);
  r.robots = static_cast<int>(s.robots.size());
  r.payloads = static_cast<int>(s.tasks.size());
  r.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& st = result.stats;
  r.build_s = st.preprocessing_s();
  r.search_s = st.search_s, r.auction_s = st.auction_s, r.schedule_s = st.schedule_s;
  for (const auto& t : result.tasks) {
    r.solved += t.status == planner::Status::solved;
    r.unscheduled += t.status == planner::Status::unscheduled;
    if (t.status == planner::Status::solved) r.estimate = std::max(r.estimate, t.estimated_finish);
  }
  r.makespan = result.schedule.makespan;
  r.bound = st.makespan_bound.value;
  r.legs = st.schedule.legs, r.give_ways = st.schedule.give_ways, r.reorders = st.schedule.reorders;
  r.iterations = st.improvement.iterations, r.accepted = st.improvement.accepted;
  r.first_pass = st.improvement.makespan_before;
  return r;
}

// Runs in a child process; the row comes back through a pipe, the peak memory from wait4.
Row run_apart(const scenario::Scenario& s, planner::Method method) {
  int fd[2];
  if (pipe(fd) != 0) std::exit(1);
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const std::string line = csv_line(run(s, method)) + "\n";
    if (write(fd[1], line.data(), line.size()) != static_cast<ssize_t>(line.size())) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  rusage use{};
  wait4(pid, &status, 0, &use);
  Row r = parse(text);
  if (r.world.empty()) {
    r.world = s.name + " (failed)";
    r.method = planner::to_string(method);
  }
  r.peak_mib = static_cast<double>(use.ru_maxrss) / 1024.0;  // Linux reports KiB
  return r;
}

void print(const Row& r, const Row* it) {
  std::printf(
      "%-12s %-4s %6d %4d/%-4d %5d %8.3f %8.3f %8.3f %9.3f %9.3f %9.1f %9.1f %6.3f %6.3f %6ld %6ld %5ld %8.1f %5ld "
      "%6.3f",
      r.world.c_str(), r.method.c_str(), r.robots, r.solved, r.payloads, r.unscheduled, r.build_s, r.search_s,
      r.auction_s, r.schedule_s, r.total_s, r.makespan, r.bound, r.bound > 0 ? r.makespan / r.bound : 0.0,
      r.estimate > 0 ? r.makespan / r.estimate : 0.0, r.legs, r.give_ways, r.reorders, r.peak_mib, r.iterations,
      r.gain());
  if (it && it->total_s > 0 && it->makespan > 0)
    std::printf("   time x%.2f, makespan x%.2f of it", r.total_s / it->total_s, r.makespan / it->makespan);
  std::printf("\n");
}

// Planning time (IT end to end and its schedule alone; the baseline end to
// end) and makespan (both methods) against fleet size, on log scales: the
// sizes span three orders of magnitude. Then IT's makespan over its proven
// lower bound, with the improvement loop and before it, on a linear scale from 1.
std::string plot(const std::vector<Row>& rows) {
  std::vector<const Row*> it, tmp;
  for (const auto& r : rows) (r.method == "it" ? it : tmp).push_back(&r);
  const double W = 1330, H = 380, left = 70, top = 40, pw = 330, ph = 260, gap = 120;
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  struct Series {
    const std::vector<const Row*>* rows;
    double (*value)(const Row&);
    const char* colour;
  };
  // Grouped bars per fleet size; seconds on a log axis of whole decades, or
  // ratios on a linear axis from 1 in quarters.
  const auto panel = [&](double x0, const char* title, const std::vector<Series>& series, bool log, const char* unit) {
    double lo = 1e300, hi = 0;
    for (const auto& s : series)
      for (const Row* r : *s.rows)
        if (s.value(*r) > 0) lo = std::min(lo, s.value(*r)), hi = std::max(hi, s.value(*r));
    if (hi <= 0) lo = 1, hi = 10;
    const double d0 = std::floor(std::log10(lo)), d1 = std::max(d0 + 1, std::ceil(std::log10(hi)));
    const double top_ratio = std::ceil(std::max(hi, 1.5) * 4) / 4;
    const auto y = [&](double v) {
      const double f = log ? (std::log10(std::max(v, 1e-300)) - d0) / (d1 - d0) : (v - 1.0) / (top_ratio - 1.0);
      return top + ph - ph * f;
    };
    std::vector<double> ticks;
    if (log)
      for (double d = d0; d <= d1; ++d) ticks.push_back(std::pow(10, d));
    else
      for (double v = 1.0; v <= top_ratio + 1e-9; v += 0.25) ticks.push_back(v);
    o << "<text x='" << x0 << "' y='" << top - 15 << "' font-weight='bold'>" << title << "</text>\n";
    o << "<line x1='" << x0 << "' y1='" << top + ph << "' x2='" << x0 + pw << "' y2='" << top + ph
      << "' stroke='black'/>\n<line x1='" << x0 << "' y1='" << top << "' x2='" << x0 << "' y2='" << top + ph
      << "' stroke='black'/>\n";
    for (const double v : ticks)
      o << "<line x1='" << x0 - 4 << "' y1='" << y(v) << "' x2='" << x0 + pw << "' y2='" << y(v)
        << "' stroke='#ddd'/><text x='" << x0 - 6 << "' y='" << y(v) + 4 << "' text-anchor='end'>" << v << "</text>\n";
    o << "<text x='" << x0 - 50 << "' y='" << top + ph / 2 << "' transform='rotate(-90 " << x0 - 50 << ' '
      << top + ph / 2 << ")' text-anchor='middle'>" << unit << "</text>\n";
    const std::size_t n = std::max<std::size_t>(1, std::max(it.size(), tmp.size()));
    const double slot = pw / static_cast<double>(n), bar = slot * 0.8 / static_cast<double>(series.size());
    for (std::size_t k = 0; k < series.size(); ++k)
      for (std::size_t i = 0; i < series[k].rows->size(); ++i) {
        const Row& r = *(*series[k].rows)[i];
        const double v = series[k].value(r);
        if (!(v > 0)) continue;
        const double x = x0 + slot * i + slot * 0.1 + bar * k;
        o << "<rect x='" << x << "' y='" << y(v) << "' width='" << bar * 0.9 << "' height='" << top + ph - y(v)
          << "' fill='" << series[k].colour << "'/>\n";
      }
    for (std::size_t i = 0; i < it.size(); ++i)
      o << "<text x='" << x0 + slot * (i + 0.5) << "' y='" << top + ph + 16 << "' text-anchor='middle' font-size='10'>"
        << it[i]->robots << "x" << it[i]->payloads << "</text>\n<text x='" << x0 + slot * (i + 0.5) << "' y='"
        << top + ph + 28 << "' text-anchor='middle' font-size='10'>" << it[i]->solved << "/" << it[i]->payloads
        << "</text>\n";
    o << "<text x='" << x0 + pw / 2 << "' y='" << top + ph + 44 << "' text-anchor='middle'>robots x payloads "
      << "(IT's payloads scheduled)</text>\n";
  };
  const auto total = [](const Row& r) { return r.build_s + r.search_s + r.auction_s + r.schedule_s; };
  const auto scheduling = [](const Row& r) { return r.schedule_s; };
  const auto makespan = [](const Row& r) { return r.makespan; };
  // 1 is as good as the bound allows; 0 (no bar) where there is no bound.
  const auto over_bound = [](const Row& r) { return r.bound > 0 ? r.makespan / r.bound : 0.0; };
  const auto first_over_bound = [](const Row& r) { return r.bound > 0 ? r.first_pass / r.bound : 0.0; };
  panel(left, "planning time, end to end",
        {{&it, total, "#4c72b0"}, {&it, scheduling, "#8172b2"}, {&tmp, total, "#dd8452"}}, true, "seconds (log)");
  panel(left + pw + gap, "makespan", {{&it, makespan, "#4c72b0"}, {&tmp, makespan, "#dd8452"}}, true, "seconds (log)");
  const double x2 = left + 2 * (pw + gap);
  panel(x2, "IT's makespan / proven lower bound", {{&it, first_over_bound, "#c6d4e8"}, {&it, over_bound, "#4c72b0"}},
        false, "makespan / bound");
  o << "<rect x='" << x2 << "' y='" << H - 18 << "' width='12' height='12' fill='#c6d4e8'/><text x='" << x2 + 16
    << "' y='" << H - 8 << "'>first pass (loop off)</text>\n<rect x='" << x2 + 160 << "' y='" << H - 18
    << "' width='12' height='12' fill='#4c72b0'/><text x='" << x2 + 176 << "' y='" << H - 8
    << "'>with the improvement loop</text>\n";
  const char* names[] = {"IT", "IT's schedule", "baseline (FFRob-style)"};
  const char* colours[] = {"#4c72b0", "#8172b2", "#dd8452"};
  for (int p = 0; p < 3; ++p)
    o << "<rect x='" << left + 150 * p << "' y='" << H - 18 << "' width='12' height='12' fill='" << colours[p]
      << "'/><text x='" << left + 150 * p + 16 << "' y='" << H - 8 << "'>" << names[p] << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  std::string sizes = "10x2,25x6,50x10,100x20,250x50,500x100,1000x200", method = "it", out, insertion = "regret";
  const std::uint64_t default_layout = bench::FleetSize{}.layout_seed;
  std::uint64_t layout = default_layout;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--replot")) {
      std::ifstream csv(std::filesystem::path(argv[i + 1]) / "scale.csv");
      std::vector<Row> rows;
      std::string line;
      for (std::getline(csv, line); std::getline(csv, line);) rows.push_back(parse(line));
      std::ofstream(std::filesystem::path(argv[i + 1]) / "scale.svg") << plot(rows);
      return rows.empty() ? 1 : 0;
    }
    if (!std::strcmp(argv[i], "--sizes"))
      sizes = argv[i + 1];
    else if (!std::strcmp(argv[i], "--method"))
      method = argv[i + 1];
    else if (!std::strcmp(argv[i], "--out"))
      out = argv[i + 1];
    else if (!std::strcmp(argv[i], "--insertion") &&
             (!std::strcmp(argv[i + 1], "regret") || !std::strcmp(argv[i + 1], "order")))
      insertion = argv[i + 1];
    else if (!std::strcmp(argv[i], "--layout") && std::sscanf(argv[i + 1], "%lu", &layout) == 1)
      continue;
    else {
      std::fprintf(stderr,
                   "usage: %s [--sizes RxP,...] [--method it|tmp|both] [--layout SEED] [--insertion regret|order]\n"
                   "          [--out DIR] | --replot DIR\n",
                   argv[0]);
      return 2;
    }
  }
  std::vector<bench::FleetSize> fleets;
  std::stringstream list(sizes);
  for (std::string item; std::getline(list, item, ',');) {
    bench::FleetSize f;
    f.layout_seed = layout;
    if (std::sscanf(item.c_str(), "%dx%d", &f.robots, &f.payloads) != 2 || f.robots < 4 || f.payloads < 1) {
      std::fprintf(stderr, "--sizes: '%s' is not ROBOTSxPAYLOADS (at least 4 robots, 1 payload)\n", item.c_str());
      return 2;
    }
    fleets.push_back(f);
  }
  if (!out.empty()) std::filesystem::create_directories(std::filesystem::path(out) / "worlds");
  std::printf("%-12s %-4s %6s %9s %5s %8s %8s %8s %9s %9s %9s %9s %6s %6s %6s %6s %5s %8s %5s %6s\n", "world", "meth",
              "robots", "solved", "unsch", "build_s", "search_s", "auction", "sched_s", "total_s", "makespan", "bound",
              "m/bnd", "m/est", "legs", "gives", "reord", "peak_MiB", "iters", "gain");
  std::vector<Row> rows;
  for (const auto& f : fleets) {
    scenario::Scenario s = bench::fleet_world(f);
    if (layout != default_layout) s.name += "L" + std::to_string(layout);  // the worlds' files apart
    if (insertion == "order") {
      s.planner.insertion = scenario::Insertion::order;
      s.name += "-order";
    }
    if (!out.empty()) std::ofstream(std::filesystem::path(out) / "worlds" / (s.name + ".yaml")) << io::scenario_yaml(s);
    std::size_t it = rows.size() + 1;  // this world's IT row, once run
    for (const auto m : {planner::Method::it, planner::Method::ffrob}) {
      if (method != "both" && method != planner::to_string(m)) continue;
      rows.push_back(run_apart(s, m));
      print(rows.back(), m == planner::Method::ffrob && it < rows.size() ? &rows[it] : nullptr);
      if (m == planner::Method::it) it = rows.size() - 1;
    }
  }
  for (const auto& r : rows)
    std::printf(
        "case %s_%s: %d/%d scheduled in %.2f s (schedule %.0f%%), makespan/bound %.3f, makespan/estimate %.3f, "
        "%.0f MiB, improvement x%.3f in %ld candidates\n",
        r.world.c_str(), r.method.c_str(), r.solved, r.payloads, r.total_s,
        r.total_s > 0 ? 100 * r.schedule_s / r.total_s : 0.0, r.bound > 0 ? r.makespan / r.bound : 0.0,
        r.estimate > 0 ? r.makespan / r.estimate : 0.0, r.peak_mib, r.gain(), r.iterations);
  if (!out.empty()) {
    std::ofstream csv(std::filesystem::path(out) / "scale.csv");
    csv << kHeader << "\n";
    for (const auto& r : rows) csv << csv_line(r) << "\n";
    std::ofstream(std::filesystem::path(out) / "scale.svg") << plot(rows);
  }
  return 0;
}
