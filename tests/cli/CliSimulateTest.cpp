// `itplan simulate` as a user runs it: a stream of payloads, the executed
// history checked by the independent checker, under faults too, arrivals
// files' errors located.
#include "support/Command.hpp"
#include "support/PlanChecker.hpp"
#include "support/PlanJson.hpp"

#include <itplan/io/Arrivals.hpp>
#include <itplan/io/ScenarioLoader.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

namespace itplan::test {
namespace {

// Checks DIR/plan.json against the scenario with the run's tasks (DIR/tasks.jsonl).
CheckReport check_history(const std::string& scenario_file, const fs::path& dir) {
  io::LoadedScenario loaded = io::load_scenario_file(scenario_file);
  loaded.scenario.tasks = io::read_arrivals_file((dir / "tasks.jsonl").string(), loaded.scenario);
  return check_plan(loaded.scenario, loaded.free_spaces, nlohmann::json::parse(slurp(dir / "plan.json")));
}

TEST(CliSimulate, APoissonStreamIsDeliveredAndTheHistoryChecks) {
  const fs::path dir = fresh_temp_dir("simulate-rate");
  const std::string river = kExamples + "river.yaml";
  const CommandRun r = itplan("simulate " + river + " --out " + dir.string() + " --rate 3 --payloads 5 --seed 4");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("delivered 5 of 5 payloads"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("online/offline"), std::string::npos) << r.out;
  const CheckReport report = check_history(river, dir);
  EXPECT_TRUE(report.ok()) << report.str();
  const nlohmann::json plan = nlohmann::json::parse(slurp(dir / "plan.json"));
  ASSERT_EQ(plan["tasks"].size(), 5u);
  double last_release = 0.0;
  for (const auto& t : plan["tasks"]) {
    EXPECT_EQ(t["status"], "solved");
    EXPECT_GE(t["release"].get<double>(), last_release);  // in release order
    last_release = t["release"].get<double>();
    EXPECT_NEAR(t["service_time"].get<double>(), t["delivered"].get<double>() - t["release"].get<double>(), 1e-9);
  }
  EXPECT_GT(last_release, 0.0);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["delivered"], 5);
  EXPECT_EQ(summary["offline"]["delivered"], 5);
  EXPECT_GT(summary["service_ratio"].get<double>(), 0.0);

  // The stream replayed from tasks.jsonl gives the same history.
  const fs::path again = fresh_temp_dir("simulate-replay");
  const CommandRun replay = itplan("simulate " + river + " --out " + again.string() + " --arrivals " +
                                   (dir / "tasks.jsonl").string() + " --seed 4");
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_EQ(untimed(nlohmann::json::parse(slurp(again / "plan.json"))), untimed(plan));
  EXPECT_EQ(slurp(again / "tasks.jsonl"), slurp(dir / "tasks.jsonl"));
}

TEST(CliSimulate, FaultsDelayTheStreamItsHistoryChecksAndBadFaultsWriteNothing) {
  const std::string river = kExamples + "river.yaml";
  const std::string stream = " --rate 3 --payloads 5 --seed 4";
  const fs::path planned = fresh_temp_dir("simulate-unfaulted"), dir = fresh_temp_dir("simulate-faults");
  ASSERT_EQ(itplan("simulate " + river + " --out " + planned.string() + stream).status, 0);
  const CommandRun r =
      itplan("simulate " + river + " --out " + dir.string() + stream + " --delays 0.05:1:30 --breakdown boat1@20:40");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("delivered 5 of 5 payloads"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("policy reorder:"), std::string::npos) << r.out;
  const CheckReport report = check_history(river, dir);
  EXPECT_TRUE(report.ok()) << report.str();
  EXPECT_NE(slurp(dir / "faults.csv").find("boat1,breakdown,20,60,"), std::string::npos);
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["execution"]["policy"], "reorder");
  EXPECT_EQ(summary["execution"]["breakdowns"], 1);
  EXPECT_GT(summary["execution"]["executed_makespan"].get<double>(),
            summary["execution"]["planned_makespan"].get<double>());
  // Nothing happens sooner than the session planned it; the stream's figures are what happened.
  const auto before = nlohmann::json::parse(slurp(planned / "plan.json"));
  const auto after = nlohmann::json::parse(slurp(dir / "plan.json"));
  ASSERT_EQ(after["tasks"].size(), before["tasks"].size());
  double span = 0.0;
  for (std::size_t i = 0; i < after["tasks"].size(); ++i) {
    EXPECT_GE(after["tasks"][i]["delivered"].get<double>(), before["tasks"][i]["delivered"].get<double>());
    span = std::max(span, after["tasks"][i]["delivered"].get<double>());
  }
  EXPECT_EQ(summary["span_s"].get<double>(), span);
  EXPECT_TRUE(after.contains("execution"));
  EXPECT_FALSE(fs::exists(planned / "faults.csv"));

  const fs::path bad = fresh_temp_dir("simulate-bad-faults");
  const CommandRun b = itplan("simulate " + river + " --out " + bad.string() + stream + " --breakdown nobody@3");
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("--breakdown: 'nobody@3': the scenario has no robot nobody"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(bad / "plan.json"));
}

TEST(CliSimulate, UnderReplanTheSessionIsToldOfABreakdownAndGivesItsPayloadsToOthers) {
  // The harbour's east bank has two trucks; truck2 breaks down for good early.
  const std::string harbour = kExamples + "harbour.yaml";
  const std::string stream = " --rate 4 --payloads 6 --seed 5 --breakdown truck2@2";
  const fs::path reorder = fresh_temp_dir("simulate-reorder"), replan = fresh_temp_dir("simulate-replan");
  const CommandRun kept = itplan("simulate " + harbour + " --out " + reorder.string() + stream + " --policy reorder");
  const CommandRun r = itplan("simulate " + harbour + " --out " + replan.string() + stream + " --policy replan");
  ASSERT_EQ(r.status, 0) << r.out << r.err;  // every payload delivered
  EXPECT_EQ(kept.status, 1) << kept.out << kept.err;
  const auto summary = nlohmann::json::parse(slurp(replan / "summary.json"));
  const auto kept_summary = nlohmann::json::parse(slurp(reorder / "summary.json"));
  EXPECT_EQ(summary["execution"]["policy"], "replan");
  EXPECT_TRUE(summary["execution"]["reaction_p50_s"].is_number());
  EXPECT_TRUE(kept_summary["execution"]["reaction_p50_s"].is_null());
  EXPECT_EQ(summary["delivered"], 6);
  EXPECT_LT(kept_summary["delivered"].get<int>(), 6);  // what waits on truck2 waits for good
  // Nothing is carried by the broken truck after it broke down.
  const auto history = nlohmann::json::parse(slurp(replan / "plan.json"));
  for (const auto& e : history["schedule"]["events"])
    if (e["robot"] == "truck2" || e.value("to", "") == "truck2") {
      EXPECT_LT(e["time"].get<double>(), 2.0) << e;
    }
  const CheckReport report = check_history(harbour, replan);
  EXPECT_TRUE(report.ok()) << report.str();
}

TEST(CliSimulate, AnArrivalsFileErrorIsLocatedAndNothingIsWritten) {
  const fs::path dir = fresh_temp_dir("simulate-bad");
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{}";  // an earlier run's: kept when this one is refused
  const std::string file = write_temp("arrivals-bad.jsonl",
                                      "{\"name\": \"a\", \"start\": [5, 30], \"goal\": [95, 30], \"release\": 5}\n"
                                      "\n"
                                      "{\"name\": \"b\", \"start\": [5, 30], \"goal\": [95], \"release\": 3}\n"
                                      "{\"name\": \"c\", \"start\": [5, 30], \"goal\": [95, 30], \"release\": 1}\n"
                                      "{\"name\": \"d\", \"start\": [5, 30], \"goal\": [95, 30] \"release\": 9}\n");
  const CommandRun r = itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --arrivals " + file);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(file + ":3:33: error: goal: expected [x, y] (two numbers), found [95]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(file + ":4:51: error: release: expected releases in order: 1 s comes after 5 s"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(file + ":5:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  EXPECT_EQ(slurp(dir / "summary.json"), "{}");

  // A point off the map is the scenario's rule, located at its line and key.
  const std::string off =
      write_temp("arrivals-off.jsonl", "{\"name\": \"a\", \"start\": [5, 30], \"goal\": [500, 30], \"release\": 0}\n");
  const CommandRun o = itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --arrivals " + off);
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find(off + ":1:33: error: goal: point (500, 30) lies outside the world bounds"), std::string::npos)
      << o.err;
  const CommandRun missing =
      itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --arrivals /nonexistent.jsonl");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent.jsonl:1:1: error: cannot read the arrivals: no such file"),
            std::string::npos)
      << missing.err;
  // A number too large for a double is an error at its line, not a crash (found by fuzzing).
  const std::string huge = write_temp("arrivals-huge.jsonl", "{\"name\": \"a\", \"start\": [1e999, 30]}\n");
  const CommandRun h = itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --arrivals " + huge);
  EXPECT_EQ(h.status, 2) << h.err;
  EXPECT_NE(h.err.find(huge + ":1:1: error: expected one JSON object a line:"), std::string::npos) << h.err;
  // --rate needs --payloads.
  EXPECT_EQ(itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --rate 2").status, 2);
}

TEST(CliSimulate, DeepLinesHugeTimesAndTinyWindowsAreBadInputNotCrashesOrHangs) {
  const fs::path dir = fresh_temp_dir("simulate-bounds");
  const std::string river = kExamples + "river.yaml";
  const std::string deep =
      write_temp("arrivals-deep.jsonl", "{\"name\": \"a\", \"start\": " + std::string(70000, '[') +
                                            std::string(70000, ']') + ", \"goal\": [95, 30], \"release\": 0}\n");
  const CommandRun d = itplan("simulate " + river + " --out " + dir.string() + " --arrivals " + deep);
  EXPECT_EQ(d.status, 2) << d.err.substr(0, 300);
  EXPECT_NE(d.err.find(deep + ":1:"), std::string::npos) << d.err.substr(0, 300);
  EXPECT_NE(d.err.find("start: expected one JSON object a line: expected values nested at most"), std::string::npos)
      << d.err.substr(0, 300);
  const std::string late = write_temp(
      "arrivals-late.jsonl", "{\"name\": \"a\", \"start\": [5, 30], \"goal\": [95, 30], \"release\": 1e300}\n");
  const CommandRun l = itplan("simulate " + river + " --out " + dir.string() + " --arrivals " + late);
  EXPECT_EQ(l.status, 2);
  EXPECT_NE(l.err.find(late + ":1:51: error: release: expected a release time from 0 to 1e+08 s"), std::string::npos)
      << l.err;
  for (const std::string window : {"1e-14", "0", "nan", "-3", "1e300"}) {
    const CommandRun w = itplan("simulate " + river + " --out " + dir.string() + " --window " + window);
    EXPECT_EQ(w.status, 2) << window;
    EXPECT_NE(w.err.find("expected a window of 0.001 to 1e8 seconds"), std::string::npos) << w.err;
  }
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
}

TEST(CliSimulate, ATimeLimitThatRunsOutSaysWhatWasNotComputed) {
  const fs::path dir = fresh_temp_dir("simulate-limit");
  std::string lines;
  for (int i = 0; i < 2000; ++i)
    lines += "{\"name\": \"p" + std::to_string(i) + "\", \"start\": [5, " + std::to_string(5 + i % 50) +
             "], \"goal\": [95, " + std::to_string(5 + (i * 7) % 50) + "], \"release\": " + std::to_string(i) + "}\n";
  const std::string file = write_temp("arrivals-many.jsonl", lines);
  const CommandRun r =
      itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --arrivals " + file + " --time-limit 1");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("offline reference not computed: the time limit ran out"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("online/offline 0.000"), std::string::npos) << r.out;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["offline"]["computed"], false);
  EXPECT_LT(summary["delivered"].get<int>(), 2000);
  EXPECT_NE(r.out.find("over the " + std::to_string(summary["delivered"].get<int>()) + " delivered"), std::string::npos)
      << r.out;
  // Every line of arrivals.csv whole, the tasks never revealed `timeout`.
  std::istringstream csv(slurp(dir / "arrivals.csv"));
  std::string row;
  int rows = 0, timeouts = 0;
  std::getline(csv, row);
  while (std::getline(csv, row)) {
    ++rows;
    timeouts += row.ends_with(",timeout");
  }
  EXPECT_EQ(rows, 2000);
  EXPECT_GT(timeouts, 0);
}

TEST(CliSimulate, TheScenarioTasksArriveAtTheirReleasesAndAWindowGathersThem) {
  const fs::path dir = fresh_temp_dir("simulate-window");
  const std::string file = write_temp("arrivals-window.jsonl",
                                      "{\"name\": \"a\", \"start\": [5, 30], \"goal\": [95, 30], \"release\": 0}\n"
                                      "{\"name\": \"b\", \"start\": [95, 20], \"goal\": [5, 20], \"release\": 4}\n"
                                      "{\"name\": \"c\", \"start\": [10, 50], \"goal\": [90, 10], \"release\": 25}\n");
  const CommandRun r =
      itplan("simulate " + kExamples + "river.yaml --out " + dir.string() + " --arrivals " + file + " --window 10");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["replannings"], 2);  // [0, 10) and [20, 30)
  const nlohmann::json plan = nlohmann::json::parse(slurp(dir / "plan.json"));
  for (const auto& e : plan["schedule"]["events"]) {
    if (e["event"] == "pickup") {
      EXPECT_GE(e["time"].get<double>(), e["task"] == "c" ? 30.0 : 10.0) << e;
    }
  }
  const CheckReport report = check_history(kExamples + "river.yaml", dir);
  EXPECT_TRUE(report.ok()) << report.str();
}

}  // namespace
}  // namespace itplan::test
