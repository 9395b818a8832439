// Execution under faults (docs/performance.md, "Execution"): fleets planned
// once, then executed by their execution graphs again and again under
// seeded faults, each run by every policy (keep, the reference, and
// reorder) on the same faults: stops while driving at 0.001, 0.01 and 0.02 a
// second of driving, each 1 to 60 s, and in a third of the runs up to 5 % of
// the robots down for 10 to 120 s at random times. Every executed history
// goes through the independent checker (tests/support/PlanChecker.hpp).
// Prints per world and delay rate the runs, collisions the checker found,
// other problems it found, deadlocks, payloads not delivered (all policies
// together), and per policy the executed makespan's loss over the planned
// one (mean and worst), with reorder's mean loss over keep's and its
// crossings turned a run, and the mean loss with no space dependencies at
// all (`free`: robots that could pass through each other, not checked: what
// the stops alone cost with the plan's order of hand-offs, below what any
// policy that keeps the plan's assignment can reach); then per world
// the graph's size and the time to build it and to execute one run (keep) as
// ratios to the time the plan took, and reorder's run time over keep's. Then runs with 5 % of the robots down for good:
// the payloads delivered, the rest stranded or waiting on them, by keep and
// reorder and by replan (the plan's tasks planned again by an online
// session told of each breakdown as it happens: run::execute_replanning),
// with replan's reassignments and reaction times. Last, a session told of
// robots late and down for a while, each call timed (the reaction to a
// fault that the execution graph carries), with the share of it that is
// replanning (search, auction, schedule; the rest mostly the graph).
// Two families of worlds: the archipelago (tests/support/FleetWorld.hpp) and
// the winding river with obstacles (tests/support/LargeWorld.hpp).
//
// Usage: itplan_bench_execution [--runs N]  (seeded runs in all, spread over the worlds; default 1000)
//                               [--sizes 25x6,50x10,100x20,250x50,1000x200]  (archipelago fleets)
//                               [--layout SEED]  (the archipelagos' layout; default 21)
//                               [--rivers 0|1]  (the two river worlds too; default 1)
//                               [--reaction-only N]  (only the last table, N faults told in all; 0: every table, 8)
//                               [--out DIR]  (DIR/execution.csv, one row a run)
//                               [--write-worlds DIR]  (each world as DIR/NAME.yaml, then ends: for
//                                                      bench/serve_reports.py and `itplan serve`)
#include "Help.hpp"

#include "support/FleetWorld.hpp"
#include "support/LargeWorld.hpp"
#include "support/PlanChecker.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/io/ExecutionJson.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/Session.hpp>
#include <itplan/run/Execute.hpp>
#include <itplan/run/SimulationUnderFaults.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <sys/resource.h>

using namespace itplan;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct World {
  std::string name;
  scenario::Scenario scenario;
};

constexpr execution::Policy kPolicies[] = {execution::Policy::keep, execution::Policy::reorder};
constexpr int kPolicyCount = 2;

struct Loss {
  double sum = 0.0, worst = 0.0;
  long reorders = 0;
  void add(double loss) {
    sum += loss;
    worst = std::max(worst, loss);
  }
};

struct Tally {
  long runs = 0, collisions = 0, problems = 0, deadlocks = 0, undelivered = 0;
  Loss loss[kPolicyCount];
  double free_sum = 0.0;
  double mean(int policy) const { return runs ? loss[policy].sum / static_cast<double>(runs) : 0.0; }
};

std::vector<World> worlds_of(const std::string& sizes, std::uint64_t layout, bool rivers) {
  std::vector<World> out;
  std::size_t from = 0;
  while (from < sizes.size()) {
    const std::size_t comma = std::min(sizes.find(',', from), sizes.size());
    int robots = 0, payloads = 0;
    if (std::sscanf(sizes.substr(from, comma - from).c_str(), "%dx%d", &robots, &payloads) == 2 && robots > 0)
      out.push_back({"archipelago " + std::to_string(robots) + "x" + std::to_string(payloads),
                     bench::fleet_world(
                         {.robots = robots, .payloads = payloads, .samples_per_island = 250, .layout_seed = layout})});
    from = comma + 1;
  }
  if (!rivers) return out;
  for (const auto& [trucks, boats, tasks] : {std::tuple{6, 3, 4}, std::tuple{15, 6, 10}}) {
    scenario::Scenario s =
        bench::large_world(2500, {.trucks_per_bank = trucks, .boats = boats, .tasks = tasks, .docks_per_bank = 4});
    out.push_back({"river " + std::to_string(2 * trucks + boats) + "x" + std::to_string(tasks), std::move(s)});
  }
  return out;
}

execution::Faults faults_for(core::Rng& rng, double rate, int robots, double horizon, bool breakdowns, bool for_good) {
  execution::Faults f;
  if (rate > 0.0) f.delays = execution::Delays{rate, 1.0, 60.0};
  if (!breakdowns) return f;
  const int down = std::max(1, static_cast<int>(std::floor(0.05 * robots * (for_good ? 1.0 : rng.uniform01()))));
  std::vector<int> order(robots);
  for (int i = 0; i < robots; ++i) order[i] = i;
  for (int i = 0; i < down; ++i) {
    std::swap(order[i], order[i + static_cast<int>(rng.below(static_cast<std::uint64_t>(robots - i)))]);
    execution::Breakdown b{order[i], rng.uniform(0.0, horizon), std::nullopt};
    if (!for_good) b.duration = rng.uniform(10.0, 120.0);
    f.breakdowns.push_back(b);
  }
  return f;
}

// Each world as a scenario file named after it ("archipelago-250x50.yaml").
int write_worlds(const std::vector<World>& worlds, const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& w : worlds) {
    std::string name = w.name;
    std::replace(name.begin(), name.end(), ' ', '-');
    const auto path = std::filesystem::path(dir) / (name + ".yaml");
    std::ofstream(path) << io::scenario_yaml(w.scenario);
    std::printf("%s\n", path.c_str());
  }
  return 0;
}

// What an operator's fleet tells a session: at eight (or `told`) times
// spread over the plan, a robot that drives there reported 5 s late, and in
// turn one down for 30 s; each call timed. The plan's tasks are added at 0,
// as `serve` is posted them; the history is checked at the end. The first
// call builds the session's execution graph whole; the others mend it.
// Last, a robot that drives down for good (which stands robots rather than
// executing a graph).
struct Reaction {
  double first_s = 0.0;
  std::vector<double> late_s, down_s;    // after the first
  double for_good_s = 0.0;               // last, one down for good
  double planning_s = 0.0, all_s = 0.0;  // of all calls: the replannings' search, auction and schedule
  long problems = 0;
  // Late reports the session refused: the pose 5 s back lay before its
  // live part (what it has moved out), so it is on no way it still holds.
  long refused = 0;
};

Reaction session_reaction(planner::Planner& planner, const io::LoadedScenario& loaded, int told) {
  Reaction out;
  planner::Session session(planner);
  const double makespan = session.add(loaded.scenario.tasks, 0.0).schedule.makespan;
  const int robots = static_cast<int>(loaded.scenario.robots.size());
  // A robot that drove over 2 m in the 5 s before t, from the k-th on.
  const auto driving = [&](int k, double t) {
    const auto& ways = session.plan().schedule.robots;
    for (int i = 0; i < robots; ++i) {
      const int r = (k * 37 + i) % robots;
      const geometry::Pose2 a = ways[r].at(t - 5.0), b = ways[r].at(t);
      if (!session.down()[r] && std::hypot(a.x - b.x, a.y - b.y) > 2.0) return r;
    }
    return -1;
  };
  for (int k = 0; k < told; ++k) {
    const double t = std::max(session.clock(), makespan * (0.05 + 0.64 * k / told));
    session.advance(t);
    const auto& ways = session.plan().schedule.robots;
    const int robot = driving(k, t);
    if (robot < 0) continue;
    const auto t0 = Clock::now();
    try {
      if (k % 2 == 0)
        session.report(robot, t, ways[robot].at(t - 5.0));
      else
        session.robot_down(robot, t, t + 30.0);
    } catch (const UsageError&) {
      ++out.refused;  // refused before anything changed
      continue;
    }
    const double took = seconds_since(t0);
    if (out.first_s == 0.0)
      out.first_s = took;
    else
      (k % 2 == 0 ? out.late_s : out.down_s).push_back(took);
    const planner::Replanning& r = session.replannings().back();
    out.planning_s += r.search_s + r.auction_s + r.schedule_s;
    out.all_s += seconds_since(t0);
  }
  const double t = std::max(session.clock(), makespan * 0.75);
  session.advance(t);
  if (const int robot = driving(told, t); robot >= 0) {
    const auto t0 = Clock::now();
    session.robot_down(robot, t, std::nullopt);
    out.for_good_s = seconds_since(t0);
  }
  session.finish();
  const auto json = nlohmann::json::parse(io::plan_json(loaded.scenario, session.history(), 7));
  out.problems = static_cast<long>(test::check_plan(loaded.scenario, loaded.free_spaces, json).problems.size());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (bench::help_asked(argc, argv)) return 0;
  long total_runs = 1000;
  std::string sizes = "25x6,50x10,100x20,250x50,1000x200", out_dir, worlds_dir;
  std::uint64_t layout = 21;
  bool rivers = true;
  int reaction_only = 0;  // faults told the session in the last table; its tables alone
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) total_runs = std::atol(argv[i + 1]);
    if (!std::strcmp(argv[i], "--sizes")) sizes = argv[i + 1];
    if (!std::strcmp(argv[i], "--layout")) layout = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--out")) out_dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--rivers")) rivers = std::atoi(argv[i + 1]) != 0;
    if (!std::strcmp(argv[i], "--write-worlds")) worlds_dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--reaction-only")) reaction_only = std::atoi(argv[i + 1]);
  }
  const std::vector<World> worlds = worlds_of(sizes, layout, rivers);
  if (!worlds_dir.empty()) return write_worlds(worlds, worlds_dir);
  // Runs spread as 1 / robots: small fleets many times, the largest a few.
  double weight = 0.0;
  for (const auto& w : worlds) weight += 1.0 / static_cast<double>(w.scenario.robots.size());
  std::FILE* csv = nullptr;
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    csv = std::fopen((std::filesystem::path(out_dir) / "execution.csv").c_str(), "w");
    if (csv)
      std::fputs(
          "world,robots,run,rate,breakdowns,for_good,policy,collisions,problems,deadlocked,undelivered,"
          "reorders,planned_makespan,executed_makespan\n",
          csv);
  }
  const double rates[] = {0.001, 0.01, 0.02};
  std::printf("%-22s %6s %6s %5s %10s %8s %9s %11s %10s %10s %10s %10s %8s %8s %10s\n", "world", "robots", "rate",
              "runs", "collisions", "problems", "deadlocks", "undelivered", "keep mean", "keep worst", "reord mean",
              "reord worst", "ratio", "turns", "free mean");
  long all_runs = 0, all_collisions = 0, all_problems = 0, all_deadlocks = 0;
  struct Figures {
    std::string world;
    std::size_t robots, steps, dependencies;
    double plan_s, graph_ratio, execute_ratio, reorder_ratio;
    long good_delivered[kPolicyCount], good_payloads, stranded[kPolicyCount];
    double good_loss[kPolicyCount];
    // Policy replan on the same faults (run::execute_replanning): the session told of each breakdown.
    long replan_delivered = 0, replan_stranded = 0, replan_reassignments = 0, replan_problems = 0;
    double replan_loss = 0.0, replan_p50_s = 0.0, replan_p99_s = 0.0;
    Reaction reaction{};  // a session told of late robots and breakdowns that end
  };
  std::vector<Figures> figures;
  for (const auto& w : worlds) {
    const io::LoadedScenario loaded = io::load_scenario_text(io::scenario_yaml(w.scenario), w.name + ".yaml");
    const auto t0 = Clock::now();
    planner::Planner planner(loaded.scenario, loaded.free_spaces, 7);
    planner.build();
    const planner::PlanResult result = planner.plan({});
    const double plan_s = seconds_since(t0);
    if (result.schedule.makespan <= 0.0) {
      std::printf("%-22s: not scheduled, left out\n", w.name.c_str());
      continue;
    }
    const scenario::Scenario& s = loaded.scenario;
    if (reaction_only > 0) {
      Figures f{};
      f.world = w.name;
      f.robots = s.robots.size();
      f.reaction = session_reaction(planner, loaded, reaction_only);
      figures.push_back(f);
      continue;
    }
    const std::string plan_text = io::plan_json(s, result, 7);
    const auto g0 = Clock::now();
    const auto graph = run::execution_graph_of(s, result.schedule, result.stats.schedule_time_step);
    const double graph_s = seconds_since(g0);
    execution::ExecutionGraph unordered = graph;
    std::erase_if(unordered.dependencies,
                  [](const execution::Dependency& d) { return d.kind == execution::DependencyKind::space; });
    unordered.crossings.clear();
    const int robots = static_cast<int>(s.robots.size());
    const long runs =
        std::max(6L, std::lround(static_cast<double>(total_runs) / (weight * static_cast<double>(robots))));
    Tally tally[3];
    double execute_s = 0.0, reorder_s = 0.0;
    for (long run = 0; run < runs; ++run) {
      core::Rng rng(1000 + static_cast<std::uint64_t>(run));
      const int k = static_cast<int>(run % 3);
      const auto faults =
          faults_for(rng, rates[k], robots, result.schedule.makespan, run % 3 == 1 || run % 9 == 0, false);
      auto& t = tally[k];
      ++t.runs;
      for (int policy = 0; policy < kPolicyCount; ++policy) {
        const auto e0 = Clock::now();
        const auto executed =
            execution::execute(result.schedule, graph, faults, 1 + static_cast<std::uint64_t>(run), kPolicies[policy]);
        (policy == 0 ? execute_s : reorder_s) += seconds_since(e0);
        const auto json = nlohmann::json::parse(io::executed_plan_json(plan_text, s, graph, executed));
        const test::CheckReport check = test::check_plan(s, loaded.free_spaces, json);
        long collisions = 0;
        for (const auto& p : check.problems) collisions += p.find("overlap") != std::string::npos;
        t.collisions += collisions;
        t.problems += static_cast<long>(check.problems.size()) - collisions;
        t.deadlocks += executed.summary.deadlocked;
        t.undelivered += static_cast<long>(executed.undelivered.size());
        t.loss[policy].add(executed.summary.executed_makespan / executed.summary.planned_makespan - 1.0);
        t.loss[policy].reorders += executed.summary.reorders;
        if (csv)
          std::fprintf(csv, "%s,%d,%ld,%g,%zu,0,%s,%ld,%zu,%ld,%zu,%ld,%.6f,%.6f\n", w.name.c_str(), robots, run,
                       rates[k], faults.breakdowns.size(), execution::to_string(kPolicies[policy]), collisions,
                       check.problems.size() - collisions, executed.summary.deadlocked, executed.undelivered.size(),
                       executed.summary.reorders, executed.summary.planned_makespan,
                       executed.summary.executed_makespan);
      }
      const auto free = execution::execute(result.schedule, unordered, faults, 1 + static_cast<std::uint64_t>(run),
                                           execution::Policy::keep);
      t.free_sum += free.summary.executed_makespan / free.summary.planned_makespan - 1.0;
    }
    for (int k = 0; k < 3; ++k) {
      const auto& t = tally[k];
      const double ratio = t.mean(0) > 0.0 ? t.mean(1) / t.mean(0) : 1.0;
      std::printf(
          "%-22s %6d %6.3f %5ld %10ld %8ld %9ld %11ld %+9.1f%% %+9.1f%% %+9.1f%% %+10.1f%% %8.2f %8.1f %+9.1f%%\n",
          w.name.c_str(), robots, rates[k], t.runs, t.collisions, t.problems, t.deadlocks, t.undelivered,
          100.0 * t.mean(0), 100.0 * t.loss[0].worst, 100.0 * t.mean(1), 100.0 * t.loss[1].worst, ratio,
          t.runs ? static_cast<double>(t.loss[1].reorders) / static_cast<double>(t.runs) : 0.0,
          t.runs ? 100.0 * t.free_sum / static_cast<double>(t.runs) : 0.0);
      all_runs += t.runs;
      all_collisions += t.collisions;
      all_problems += t.problems;
      all_deadlocks += t.deadlocks;
    }
    std::fflush(stdout);
    // 5 % of the robots down for good, at 0.01 stops a second.
    core::Rng rng(77);
    const auto faults = faults_for(rng, 0.01, robots, result.schedule.makespan, true, true);
    Figures f{w.name,
              s.robots.size(),
              graph.step_count(),
              graph.dependencies.size(),
              plan_s,
              graph_s / plan_s,
              execute_s / static_cast<double>(runs) / plan_s,
              execute_s > 0.0 ? reorder_s / execute_s : 1.0,
              {},
              0,
              {},
              {}};
    for (int policy = 0; policy < kPolicyCount; ++policy) {
      const auto executed = execution::execute(result.schedule, graph, faults, 77, kPolicies[policy]);
      f.stranded[policy] = 0;
      for (const auto& u : executed.undelivered) f.stranded[policy] += u.stranded;
      f.good_delivered[policy] = executed.summary.delivered;
      f.good_payloads = executed.summary.payloads;
      f.good_loss[policy] = executed.summary.executed_makespan / executed.summary.planned_makespan - 1.0;
    }
    {
      run::ExecuteRequest request;
      request.faults = faults;
      request.policy = "replan";
      request.seed = 77;
      const io::PlanRecord record = io::read_plan_record(s, plan_text, "plan.json");
      const run::ExecutedPlan replanned = run::execute_replanning(planner, record, 7, request);
      const auto& m = replanned.run.summary;
      f.replan_delivered = m.delivered;
      for (const auto& u : replanned.run.undelivered) f.replan_stranded += u.stranded;
      f.replan_reassignments = m.reassignments;
      f.replan_loss = m.executed_makespan / m.planned_makespan - 1.0;
      const auto summary = nlohmann::json::parse(replanned.summary_json);
      f.replan_p50_s = summary["reaction_p50_s"].get<double>();
      f.replan_p99_s = summary["reaction_p99_s"].get<double>();
      const auto json = nlohmann::json::parse(replanned.plan_json);
      f.replan_problems = static_cast<long>(test::check_plan(s, loaded.free_spaces, json).problems.size());
    }
    f.reaction = session_reaction(planner, loaded, 8);
    figures.push_back(f);
  }
  if (csv) std::fclose(csv);
  if (reaction_only == 0) {
    std::printf("\nall: %ld runs, %ld collisions, %ld other problems, %ld deadlocks\n\n", all_runs, all_collisions,
                all_problems, all_deadlocks);
    std::printf("%-22s %6s %8s %12s %8s %12s %14s %14s\n", "world", "robots", "steps", "dependencies", "plan s",
                "graph/plan", "one run/plan", "reorder/keep");
    for (const auto& f : figures)
      std::printf("%-22s %6zu %8zu %12zu %8.2f %12.4f %14.4f %14.2f\n", f.world.c_str(), f.robots, f.steps,
                  f.dependencies, f.plan_s, f.graph_ratio, f.execute_ratio, f.reorder_ratio);
    std::printf("\n5 %% of the robots down for good at random times (0.01 stops a second):\n");
    std::printf("%-22s %6s %8s %10s %9s %14s\n", "world", "robots", "policy", "delivered", "stranded", "makespan loss");
    for (const auto& f : figures)
      for (int policy = 0; policy < kPolicyCount; ++policy) {
        std::printf("%-22s %6zu %8s %5ld of %-3ld %9ld ", f.world.c_str(), f.robots,
                    execution::to_string(kPolicies[policy]), f.good_delivered[policy], f.good_payloads,
                    f.stranded[policy]);
        if (f.good_delivered[policy] > 0)
          std::printf("%+13.1f%%\n", 100.0 * f.good_loss[policy]);
        else
          std::printf("%14s\n", "none arrived");
      }
    std::printf("\npolicy replan on the same faults (the session told of each breakdown as it happens):\n");
    std::printf("%-22s %6s %10s %9s %14s %13s %14s %14s %9s\n", "world", "robots", "delivered", "stranded",
                "makespan loss", "reassigned", "reaction p50", "reaction p99", "problems");
    for (const auto& f : figures)
      std::printf("%-22s %6zu %5ld of %-3ld %9ld %+13.1f%% %13ld %12.1f ms %12.1f ms %9ld\n", f.world.c_str(), f.robots,
                  f.replan_delivered, f.good_payloads, f.replan_stranded, 100.0 * f.replan_loss, f.replan_reassignments,
                  1e3 * f.replan_p50_s, 1e3 * f.replan_p99_s, f.replan_problems);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("\na session told of a robot 5 s late and one down for 30 s, %d times each over the plan\n",
              std::max(reaction_only, 8) / 2);
  std::printf("(the first call builds its execution graph whole, the others mend it):\n");
  std::printf("%-22s %6s %12s %14s %14s %14s %14s %12s %10s %9s %8s\n", "world", "robots", "first", "late median",
              "late worst", "down median", "down worst", "for good", "replanning", "problems", "refused");
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const auto worst = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  for (const auto& f : figures)
    std::printf("%-22s %6zu %9.1f ms %11.1f ms %11.1f ms %11.1f ms %11.1f ms %9.1f ms %9.0f%% %9ld %8ld\n",
                f.world.c_str(), f.robots, 1e3 * f.reaction.first_s, 1e3 * median(f.reaction.late_s),
                1e3 * worst(f.reaction.late_s), 1e3 * median(f.reaction.down_s), 1e3 * worst(f.reaction.down_s),
                1e3 * f.reaction.for_good_s,
                f.reaction.all_s > 0.0 ? 100.0 * f.reaction.planning_s / f.reaction.all_s : 0.0, f.reaction.problems,
                f.reaction.refused);
  std::printf("\npeak memory: %.0f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  long replan_problems = 0;
  for (const auto& f : figures) replan_problems += f.replan_problems;
  return all_collisions + all_problems + all_deadlocks + replan_problems == 0 ? 0 : 1;
}
