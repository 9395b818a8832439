// run::run_scenario, the one pipeline of `plan`, `bench`, `place` and the
// Python module, and run::bench_row, the one bench row of the CSV and the
// sweep: the seed rule, placement before building, a stop while placing,
// a template that cannot be built, and the row against `itplan bench`'s.
#include "support/Command.hpp"
#include "support/PlanJson.hpp"
#include "support/Planning.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/run/BenchRow.hpp>
#include <itplan/run/Run.hpp>
#include <itplan/run/Simulation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <clocale>
#include <set>
#include <sstream>

namespace itplan::test {
namespace {

TEST(Run, TheSeedIsTheCallersElseTheScenariosElseTheDefault) {
  scenario::Scenario s;
  EXPECT_EQ(run::seed_for(s, std::nullopt), run::kDefaultSeed);
  s.seed = 9;
  EXPECT_EQ(run::seed_for(s, std::nullopt), 9u);
  EXPECT_EQ(run::seed_for(s, 3), 3u);
}

TEST(Run, AutomaticPlacementsAreResolvedThenBuiltAndPlannedAsPlanDoes) {
  const io::LoadedScenario loaded = io::load_scenario_file(kExamples + "river-auto.yaml");
  std::vector<run::Stage> stages;
  run::RunOptions options{.seed = 7};
  options.stage = [&](run::Stage s, const run::RunResult& so_far) {
    stages.push_back(s);
    if (s == run::Stage::building) {
      EXPECT_TRUE(so_far.placement.has_value());
    }
    if (s == run::Stage::planning) {
      EXPECT_TRUE(so_far.planner.has_value());
    }
  };
  const run::RunResult r = run::run_scenario(loaded, options);
  EXPECT_EQ(stages, (std::vector<run::Stage>{run::Stage::placing, run::Stage::building, run::Stage::planning}));
  ASSERT_TRUE(r.placement);
  ASSERT_TRUE(r.planner);
  EXPECT_EQ(r.status(), planner::Status::solved);
  EXPECT_EQ(r.seed, 7u);
  for (const auto& p : r.planner->scenario().placements) EXPECT_TRUE(p.pose.has_value());
  EXPECT_GE(r.preprocessing_s(), r.placing_s());
  EXPECT_GT(r.placing_s(), 0.0);
  // plan.json as `itplan plan --seed 7` writes it, apart from the timings.
  const fs::path dir = fresh_temp_dir("itplan-run-plan");
  ASSERT_EQ(itplan("plan " + kExamples + "river-auto.yaml --seed 7 -q --out " + dir.string()).status, 0);
  EXPECT_EQ(untimed(nlohmann::json::parse(io::plan_json(r.planner->scenario(), r.result, r.seed))),
            untimed(nlohmann::json::parse(slurp(dir / "plan.json"))));
  fs::remove_all(dir);
}

TEST(Run, AStopWhilePlacingEndsTheRunWithoutAPlanner) {
  const io::LoadedScenario loaded = io::load_scenario_file(kExamples + "river-auto.yaml");
  const core::CancelToken cancel;
  cancel.cancel();
  run::RunOptions options;
  options.stop.cancelled_by(cancel);
  const run::RunResult r = run::run_scenario(loaded, options);
  EXPECT_FALSE(r.planner);
  EXPECT_EQ(r.status(), planner::Status::cancelled);
  const run::BenchRow row = run::bench_row(r, planner::Method::it);
  EXPECT_FALSE(row.solved());
  const auto fields = run::bench_csv_fields(row);
  EXPECT_EQ(fields[5], "");  // makespan
  EXPECT_EQ(fields[13], "cancelled");
  EXPECT_EQ(fields.back(), "");  // makespan_lower_bound
}

TEST(Run, ATemplateThatCannotBeBuiltIsBadInputAtItsParticipant) {
  // The truck's way in starts on the boat's interaction pose: the template cannot be built.
  const io::LoadedScenario loaded =
      io::load_scenario_text(replaced(example("river"), "start: [-8, 0, 0]", "start: [2.5, 0, 0]"), "river.yaml");
  try {
    run::run_scenario(loaded, {});
    ADD_FAILURE() << "a template whose participant starts blocked was built";
  } catch (const io::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const auto& d = e.diagnostics()[0];
    EXPECT_EQ(d.line, 39) << d.str();
    EXPECT_EQ(d.path, "templates.dock.participants[0]") << d.str();
    EXPECT_NE(d.message.find("its start [2.5, 0, 0] is blocked"), std::string::npos) << d.str();
  }
}

TEST(Run, ArrivalsCsvQuotesNamesAndIgnoresTheLocale) {
  const std::vector<run::ArrivalRow> rows = {{.task = "crate, large",
                                              .release = 1.5,
                                              .pickup = 12.25,
                                              .delivered = 40.0,
                                              .service_time = 38.5,
                                              .replan_s = 0.004,
                                              .status = "solved"},
                                             {.task = "the \"late\" one", .release = 2.0, .status = "unscheduled"}};
  const std::string expected =
      "task,release,pickup,delivered,service_time,replan_s,status\n"
      "\"crate, large\",1.500000,12.250000,40.000000,38.500000,0.004000,solved\n"
      "\"the \"\"late\"\" one\",2.000000,,,,0.000000,unscheduled\n";
  EXPECT_EQ(run::arrivals_csv(rows), expected);
  // printf follows LC_NUMERIC: "1,500000" would split the field.
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8"})
    if (std::setlocale(LC_NUMERIC, name)) {
      const std::string comma = run::arrivals_csv(rows);
      std::setlocale(LC_NUMERIC, "C");
      EXPECT_EQ(comma, expected) << name;
      return;
    }
  GTEST_SKIP() << "no de_DE locale is installed (scripts/install-deps.sh makes it)";
}

TEST(Run, TheBenchRowIsTheOneTheBenchCsvHolds) {
  const io::LoadedScenario loaded = io::load_scenario_file(kExamples + "river.yaml");
  const fs::path dir = fresh_temp_dir("itplan-run-bench");
  fs::create_directories(dir);
  ASSERT_EQ(
      itplan("bench " + kExamples + "river.yaml --trials 2 --seed 11 --method both --out " + (dir / "b.csv").string())
          .status,
      0);
  std::istringstream csv(slurp(dir / "b.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, run::bench_csv_header());
  std::vector<std::string> columns;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) columns.push_back(name);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const std::set<std::string> timings = {"preprocessing_s", "planning_s", "task_planning_s", "schedule_s"};
  for (const char* name :
       {"makespan", "makespan_lower_bound", "preprocessing_s", "planning_s", "task_planning_s", "schedule_s"})
    ASSERT_LT(column(name), columns.size()) << name << " is not a column of " << line;
  for (const std::uint64_t seed : {11u, 12u})
    for (const auto method : {planner::Method::it, planner::Method::ffrob}) {
      ASSERT_TRUE(std::getline(csv, line));
      const auto row = run::bench_row(run::run_scenario(loaded, {.seed = seed, .method = method}), method);
      std::vector<std::string> theirs;
      std::stringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) theirs.push_back(f);
      if (line.ends_with(",")) theirs.emplace_back();
      const auto ours = run::bench_csv_fields(row);
      ASSERT_EQ(theirs.size(), ours.size()) << line;
      for (std::size_t i = 0; i < ours.size(); ++i) {
        if (timings.count(columns[i])) continue;
        EXPECT_EQ(theirs[i], ours[i]) << columns[i] << " of " << line;
      }
      // The bound column is the plan's bound, at most its makespan.
      if (row.solved()) {
        const double bound = std::stod(theirs[column("makespan_lower_bound")]);
        EXPECT_GT(bound, 0.0);
        EXPECT_LE(bound, std::stod(theirs[column("makespan")]));
      }
    }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace itplan::test
