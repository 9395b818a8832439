// run::simulate and run::write_export called as a program would, without the
// command line: a stream served by the session with its offline reference,
// and each export format written whole or not at all.
#include "support/Command.hpp"
#include "support/PlanChecker.hpp"

#include <itplan/Error.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/run/Export.hpp>
#include <itplan/run/Run.hpp>
#include <itplan/run/Simulation.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace itplan::test {
namespace {

run::RunResult planned_river() {
  const io::LoadedScenario loaded = io::load_scenario_file(kExamples + "river.yaml");
  return run::run_scenario(loaded, {.seed = 4});
}

TEST(RunSimulate, AStreamIsServedAsItArrivesAndTheHistoryPassesTheChecker) {
  const io::LoadedScenario loaded = io::load_scenario_file(kExamples + "river.yaml");
  run::RunResult r = run::run_scenario(loaded, {.seed = 4});
  ASSERT_TRUE(r.planner);
  const std::vector<scenario::Task> stream = run::poisson_stream(*r.planner, 3.0, 4, 4);
  ASSERT_EQ(stream.size(), 4u);
  EXPECT_EQ(run::poisson_stream(*r.planner, 3.0, 4, 4).front().start, stream.front().start);  // seeded
  const run::Simulation sim = run::simulate(*r.planner, stream, {});
  ASSERT_EQ(sim.rows.size(), 4u);
  for (const run::ArrivalRow& row : sim.rows) {
    EXPECT_EQ(row.status, "solved") << row.task;
    EXPECT_GE(row.pickup, row.release) << row.task;
    EXPECT_GT(row.delivered, row.pickup) << row.task;
    EXPECT_NEAR(row.service_time, row.delivered - row.release, 1e-9) << row.task;
  }
  EXPECT_TRUE(std::is_sorted(sim.tasks.begin(), sim.tasks.end(),
                             [](const auto& a, const auto& b) { return a.release < b.release; }));
  EXPECT_EQ(sim.summary.payloads, 4);
  EXPECT_EQ(sim.summary.delivered, 4);
  EXPECT_TRUE(sim.offline_computed);
  EXPECT_EQ(sim.summary.offline_delivered, 4);
  EXPECT_GT(sim.summary.service_ratio, 0.0);
  // The executed history is a plan an independent checker accepts.
  scenario::Scenario s = r.planner->scenario();
  s.tasks = sim.history.queried;
  const auto report = check_plan(s, loaded.free_spaces, nlohmann::json::parse(io::plan_json(s, sim.history, 4)));
  EXPECT_TRUE(report.ok()) << report.str();
  // The planner is as built afterwards: the scenario's own tasks plan as before.
  const planner::PlanResult again = r.planner->plan();
  EXPECT_EQ(again.status, planner::Status::solved);
  EXPECT_EQ(again.tasks.size(), r.result.tasks.size());
}

TEST(RunExport, EachFormatIsWrittenWholeAndABagOverItsLimitLeavesNothing) {
  const run::RunResult r = planned_river();
  ASSERT_TRUE(r.planner);
  const std::string plan = io::plan_json(r.planner->scenario(), r.result, r.seed);
  const fs::path dir = fresh_temp_dir("itplan-run-export");
  fs::create_directories(dir);
  run::write_export(r.planner->scenario(), plan, "plan.json", (dir / "t.csv").string(), exports::Format::csv, 10.0);
  const std::string csv = slurp(dir / "t.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "robot,t,x,y,theta");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 10);
  run::write_export(r.planner->scenario(), plan, "plan.json", (dir / "p.mcap").string(), exports::Format::mcap, 10.0);
  EXPECT_EQ(slurp(dir / "p.mcap").substr(0, 8), std::string("\x89MCAP0\r\n", 8));
  // An estimate over the limit is refused before a byte is written.
  EXPECT_THROW(run::write_export(r.planner->scenario(), plan, "plan.json", (dir / "big.mcap").string(),
                                 exports::Format::mcap, 10.0, 1000.0),
               OutputError);
  EXPECT_FALSE(fs::exists(dir / "big.mcap"));
  EXPECT_FALSE(fs::exists(dir / "big.mcap.partial"));
  // A plan of another scenario is bad input at its place in plan.json.
  std::string other = plan;
  other.replace(other.find("\"truck1\""), 8, "\"nobody\"");
  EXPECT_THROW(run::write_export(r.planner->scenario(), other, "plan.json", (dir / "x.csv").string(),
                                 exports::Format::csv, 10.0),
               io::InputError);
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace itplan::test
