// `itplan execute` and `itplan plan --execution` as a user runs them: the
// executed history checked by the independent checker, no faults giving the
// plan back, a robot down for good naming its payload (exit 1), bad fault
// options refused with what was expected and nothing written (exit 2), a
// plan whose robots meet as planned executed with a warning, and a fleet's
// crossings turned round by the default policy, reorder.
#include "support/Command.hpp"
#include "support/FleetWorld.hpp"
#include "support/PlanChecker.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace itplan::test {
namespace {

const std::string kHarbour = kExamples + "harbour.yaml";

// A harbour plan with its execution graph, planned once for the tests here.
const fs::path& harbour_plan() {
  static const fs::path dir = [] {
    const fs::path d = fresh_temp_dir("execute-plan");
    const CommandRun r = itplan("plan " + kHarbour + " --out " + d.string() + " --execution --seed 7");
    EXPECT_EQ(r.status, 0) << r.err;
    return d;
  }();
  return dir;
}

CheckReport check_file(const fs::path& plan) {
  const io::LoadedScenario loaded = io::load_scenario_file(kHarbour);
  return check_plan(loaded.scenario, loaded.free_spaces, nlohmann::json::parse(slurp(plan)));
}

TEST(CliExecute, PlanExecutionWritesTheGraphEveryStepOfWhichThePlanKeeps) {
  const auto plan = nlohmann::json::parse(slurp(harbour_plan() / "plan.json"));
  ASSERT_TRUE(plan.contains("execution"));
  const auto& ex = plan["execution"];
  EXPECT_GT(ex["time_step"].get<double>(), 0.0);
  EXPECT_EQ(ex["robots"].size(), plan["schedule"]["robots"].size());
  EXPECT_FALSE(ex["dependencies"].empty());
  for (const auto& d : ex["dependencies"]) {
    EXPECT_TRUE(d["kind"] == "space" || d["kind"] == "handoff");
    EXPECT_NE(d["robot"], d["after"]["robot"]);
  }
  EXPECT_TRUE(check_file(harbour_plan() / "plan.json").ok());
}

TEST(CliExecute, DelaysAndABreakdownGiveAHistoryTheCheckerAcceptsTheSameWayEveryTime) {
  const fs::path a = fresh_temp_dir("execute-a"), b = fresh_temp_dir("execute-b");
  const std::string args = "execute " + (harbour_plan() / "plan.json").string() + " --scenario " + kHarbour +
                           " --delays 0.05:1:30 --breakdown boat1@20:40 --close 0@5:15 --seed 3 --policy keep --out ";
  const CommandRun r = itplan(args + a.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("policy keep: delivered 2 of 2 payloads"), std::string::npos) << r.out;
  const CheckReport report = check_file(a / "plan.json");
  EXPECT_TRUE(report.ok()) << report.str();
  const auto summary = nlohmann::json::parse(slurp(a / "summary.json"));
  EXPECT_EQ(summary["policy"], "keep");
  EXPECT_EQ(summary["delivered"], 2);
  EXPECT_EQ(summary["deadlocked_robots"], 0);
  EXPECT_GT(summary["executed_makespan"].get<double>(), summary["planned_makespan"].get<double>());
  const std::string faults = slurp(a / "faults.csv");
  EXPECT_EQ(faults.rfind("robot,kind,start,end,where\n", 0), 0u) << faults;
  EXPECT_NE(faults.find("boat1,breakdown,20,60,"), std::string::npos) << faults;
  EXPECT_NE(faults.find(",closure,5,15,0\n"), std::string::npos) << faults;
  EXPECT_NE(faults.find(",delay,"), std::string::npos) << faults;
  ASSERT_EQ(itplan(args + b.string()).status, 0);
  EXPECT_EQ(slurp(a / "plan.json"), slurp(b / "plan.json"));
  EXPECT_EQ(slurp(a / "faults.csv"), slurp(b / "faults.csv"));
}

TEST(CliExecute, WithNoFaultsTheHistoryIsThePlan) {
  const fs::path dir = fresh_temp_dir("execute-none");
  const CommandRun r = itplan("execute " + (harbour_plan() / "plan.json").string() + " --scenario " + kHarbour +
                              " --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto planned = nlohmann::json::parse(slurp(harbour_plan() / "plan.json"));
  const auto executed = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_EQ(executed["schedule"], planned["schedule"]);
  EXPECT_EQ(executed["tasks"], planned["tasks"]);
  EXPECT_EQ(executed["execution"]["time_step"], planned["stats"]["schedule_time_step"]);
  // The graph is on the grid the plan says it was scheduled on.
  auto finer = planned;
  const double h = planned["stats"]["schedule_time_step"].get<double>() / 2.0;
  finer["stats"]["schedule_time_step"] = h;
  const std::string finer_plan = write_temp("execute-finer.json", finer.dump());
  const fs::path again = fresh_temp_dir("execute-finer");
  ASSERT_EQ(itplan("execute " + finer_plan + " --scenario " + kHarbour + " --out " + again.string()).status, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(again / "plan.json"))["execution"]["time_step"].get<double>(), h);
  EXPECT_EQ(slurp(dir / "faults.csv"), "robot,kind,start,end,where\n");
}

// A plan edited by hand so that a truck stands on another's way the whole
// time: no order of steps keeps them apart, and execute says so (a plan
// itplan writes never has such a conflict: the test above has no warning).
TEST(CliExecute, APlanWhoseRobotsMeetAsPlannedIsExecutedWithAWarning) {
  auto plan = nlohmann::json::parse(slurp(harbour_plan() / "plan.json"));
  auto& robots = plan["schedule"]["robots"];
  ASSERT_EQ(robots[0]["robot"], "truck1");
  // truck1 drives along y = 30 through x = 37.
  bool passes = false;
  for (const auto& point : robots[0]["trajectory"])
    passes =
        passes || (std::abs(point[1].get<double>() - 37.0) < 1e-6 && std::abs(point[2].get<double>() - 30.0) < 1e-6);
  ASSERT_TRUE(passes);
  robots[2]["trajectory"] = nlohmann::json::array({{0.0, 37.0, 30.0, 0.0}, {80.0, 37.0, 30.0, 0.0}});
  const std::string edited = write_temp("execute-meeting.json", plan.dump());
  const fs::path dir = fresh_temp_dir("execute-meeting");
  const CommandRun r = itplan("execute " + edited + " --scenario " + kHarbour + " --out " + dir.string());
  EXPECT_NE(r.err.find("warning: the schedule itself has"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("execute-meeting.json"), std::string::npos) << r.err;
  const CommandRun clean = itplan("execute " + (harbour_plan() / "plan.json").string() + " --scenario " + kHarbour +
                                  " --out " + fresh_temp_dir("execute-clean").string());
  EXPECT_EQ(clean.err.find("warning"), std::string::npos) << clean.err;
}

TEST(CliExecute, ARobotDownForGoodWithAPayloadIsNamedAndTheRunExitsOne) {
  const auto plan = nlohmann::json::parse(slurp(harbour_plan() / "plan.json"));
  const auto& pickup = plan["schedule"]["events"][0];
  const std::string robot = pickup["robot"], task = pickup["task"];
  const double t = pickup["time"].get<double>() + 1.0;
  const fs::path dir = fresh_temp_dir("execute-stranded");
  const CommandRun r = itplan("execute " + (harbour_plan() / "plan.json").string() + " --scenario " + kHarbour +
                              " --breakdown " + robot + "@" + std::to_string(t) + " --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("payload " + task + ": stranded on " + robot), std::string::npos) << r.err;
  const auto history = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_EQ(history["status"], "stranded");
  for (const auto& x : history["tasks"]) {
    if (x["task"] == task) {
      EXPECT_EQ(x["stranded"]["robot"], robot);
    }
  }
  EXPECT_TRUE(check_file(dir / "plan.json").ok());
}

TEST(CliExecute, ReplanGivesABrokenRobotsTaskToAnotherWhereReorderLeavesItUndelivered) {
  // Both payloads released at 40 s: not begun when the robot breaks down at 5 s.
  std::string text = slurp(kHarbour);
  for (std::size_t at = text.find("radius: 1.0}"); at != std::string::npos; at = text.find("radius: 1.0}", at + 1))
    text.replace(at, 12, "radius: 1.0, release: 40}");
  const std::string scenario = write_temp("harbour-released.yaml", text);
  const fs::path planned = fresh_temp_dir("execute-replan-plan");
  ASSERT_EQ(itplan("plan " + scenario + " --out " + planned.string() + " --seed 7").status, 0);
  const auto plan = nlohmann::json::parse(slurp(planned / "plan.json"));
  const std::string broken = plan["tasks"][0]["subtasks"].back()["robot"];
  const std::string args = "execute " + (planned / "plan.json").string() + " --scenario " + scenario + " --breakdown " +
                           broken + "@5 --out ";
  const fs::path reorder = fresh_temp_dir("execute-replan-reorder"), replan = fresh_temp_dir("execute-replan");
  const CommandRun kept = itplan(args + reorder.string() + " --policy reorder");
  EXPECT_EQ(kept.status, 1) << kept.out << kept.err;
  const CommandRun r = itplan(args + replan.string() + " --policy replan");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("policy replan: delivered 2 of 2 payloads"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(slurp(replan / "summary.json"));
  EXPECT_EQ(summary["policy"], "replan");
  EXPECT_GE(summary["reassignments"].get<long>(), 1);
  EXPECT_TRUE(summary["reaction_p50_s"].is_number());
  EXPECT_EQ(summary["planned_makespan"], plan["schedule"]["makespan"]);
  const auto history = nlohmann::json::parse(slurp(replan / "plan.json"));
  for (const auto& task : history["tasks"])
    for (const auto& sub : task["subtasks"]) EXPECT_NE(sub["robot"], broken) << task["task"];
  const io::LoadedScenario loaded = io::load_scenario_file(scenario);
  const CheckReport report = check_plan(loaded.scenario, loaded.free_spaces, history);
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(CliExecute, TheDefaultPolicyReorderTurnsAFleetsCrossingsRoundAndTheCheckerAcceptsIt) {
  const fs::path dir = fresh_temp_dir("execute-fleet");
  const fs::path scenario = write_temp(
      "execute-fleet.yaml", io::scenario_yaml(bench::fleet_world(
                                {.robots = 30, .payloads = 8, .samples_per_island = 250, .layout_seed = 5})));
  const fs::path planned = dir / "planned";
  const CommandRun p = itplan("plan " + scenario.string() + " --out " + planned.string() + " --execution --seed 7");
  ASSERT_EQ(p.status, 0) << p.err;
  const auto plan = nlohmann::json::parse(slurp(planned / "plan.json"));
  const auto& crossings = plan["execution"]["crossings"];
  ASSERT_FALSE(crossings.empty());
  for (const auto& x : crossings) {
    EXPECT_EQ(x["turn"]["robot"], x["first"]);
    EXPECT_EQ(x["turn"]["after"]["robot"], x["second"]);
    for (const auto& i : x["keep"])
      EXPECT_EQ(plan["execution"]["dependencies"][i.get<std::size_t>()]["robot"], x["second"]);
  }
  const io::LoadedScenario loaded = io::load_scenario_file(scenario);
  long reorders = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const fs::path out = dir / ("run" + std::to_string(seed));
    const CommandRun r = itplan("execute " + (planned / "plan.json").string() + " --scenario " + scenario.string() +
                                " --delays 0.02:1:60 --seed " + std::to_string(seed) + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("policy reorder:"), std::string::npos) << r.out;
    const auto history = nlohmann::json::parse(slurp(out / "plan.json"));
    const CheckReport report = check_plan(loaded.scenario, loaded.free_spaces, history);
    EXPECT_TRUE(report.ok()) << "seed " << seed << ": " << report.str();
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(summary["policy"], "reorder");
    long turned = 0;
    for (const auto& x : history["execution"]["crossings"]) turned += x["turned"].get<bool>();
    EXPECT_EQ(turned, summary["reorders"].get<long>());
    reorders += turned;
  }
  EXPECT_GT(reorders, 0);
}

TEST(CliExecute, BadFaultOptionsSayWhatWasExpectedAndWriteNothing) {
  const std::string plan = (harbour_plan() / "plan.json").string();
  struct Case {
    std::string option, says;
  };
  for (const Case& c :
       {Case{"--breakdown nobody@3", "--breakdown: 'nobody@3': the scenario has no robot nobody"},
        Case{"--breakdown boat1@soon", "expected ROBOT@T or ROBOT@T:DURATION"},
        Case{"--delays 0.1:5", "--delays: '0.1:5': expected RATE:MIN:MAX"},
        Case{"--delays 0.1:9:3", "MAX is below MIN"}, Case{"--close 99@1:2", "--close: '99@1:2': the plan has"},
        Case{"--close 0@5:1", "T2 is before T1"}}) {
    const fs::path dir = fresh_temp_dir("execute-bad");
    const CommandRun r =
        itplan("execute " + plan + " --scenario " + kHarbour + " " + c.option + " --out " + dir.string());
    EXPECT_EQ(r.status, 2) << c.option;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.option << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "plan.json")) << c.option;
  }
  const fs::path dir = fresh_temp_dir("execute-policy");
  EXPECT_EQ(itplan("execute " + plan + " --scenario " + kHarbour + " --policy fastest --out " + dir.string()).status,
            2);
  // A plan of another scenario is refused where it does not fit.
  const CommandRun other = itplan("execute " + plan + " --scenario " + kRiver + " --out " + dir.string());
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("plan.json:"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace itplan::test
