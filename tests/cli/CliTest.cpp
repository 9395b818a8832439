// The itplan command as a user runs it: output, messages and exit statuses.
#include "support/Command.hpp"
#include "support/PlanJson.hpp"
#include "support/ScenarioText.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace itplan::test {
namespace {

TEST(Cli, ValidatePrintsASummaryOfEachExample) {
  for (const char* name : {"river", "field", "lake"}) {
    const CommandRun r = itplan("validate " + kExamples + name + ".yaml");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(std::string("scenario ") + name), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("valid"), std::string::npos);
    EXPECT_NE(r.out.find("free area"), std::string::npos);
    EXPECT_EQ(r.err, "");
  }
  const CommandRun river = itplan("validate " + kExamples + "river.yaml");
  EXPECT_NE(river.out.find("truck: on land, box 2 x 1 m, 1.5 m/s, 1 rad/s, free area 5302.0 m^2"), std::string::npos)
      << river.out;
  EXPECT_NE(river.out.find("boat: on water, box 3 x 1.2 m, 2 m/s, 1 rad/s, free area 600.0 m^2"), std::string::npos);
  EXPECT_NE(river.out.find("robots: 3"), std::string::npos);
  EXPECT_NE(river.out.find("placements: 2"), std::string::npos);
  const CommandRun turning = itplan("validate " + kExamples + "river-turning.yaml");
  EXPECT_NE(turning.out.find("boat: on water, box 3 x 1.2 m, 2 m/s, 1 rad/s, reeds_shepp turning no tighter than 6 m, "
                             "free area 600.0 m^2"),
            std::string::npos)
      << turning.out;
}

TEST(Cli, BadInputListsEveryProblemAndExitsWithTwo) {
  std::string text = with_line(14, "    speed: -1");
  text = with_line(21, "  - {name: boat1, type: boat, start: [30, 50, 1.5708]}", text);
  const std::string file = write_temp("itplan-cli-bad.yaml", text);
  const CommandRun r = itplan("validate " + file);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file + ":14:12: error: agent_types.truck.speed: expected a positive speed, found -1"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(file + ":21:" + std::to_string(column_of(text, 21, "[30")) + ": error: robots[1].start:"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("invalid, 2 errors"), std::string::npos) << r.out;
  fs::remove(file);
}

TEST(Cli, StrictTurnsWarningsIntoErrors) {
  const std::string file = write_temp("itplan-cli-warn.yaml", insert_line(2, "nmae: typo"));
  const CommandRun lenient = itplan("validate " + file);
  EXPECT_EQ(lenient.status, 0);
  EXPECT_NE(lenient.err.find(":2:1: warning: nmae: unknown key 'nmae'; did you mean 'name'?"), std::string::npos)
      << lenient.err;
  const CommandRun strict = itplan("validate --strict " + file);
  EXPECT_EQ(strict.status, 2);
  EXPECT_NE(strict.err.find(":2:1: error: nmae: unknown key"), std::string::npos) << strict.err;
  fs::remove(file);
}

TEST(Cli, MissingFileIsBadInput) {
  const CommandRun r = itplan("validate /no/such/file.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/no/such/file.yaml:1:1: error: cannot read the file"), std::string::npos) << r.err;
}

TEST(Cli, HelpAndUsageErrors) {
  const CommandRun help = itplan("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("validate"), std::string::npos);
  const CommandRun sub = itplan("validate --help");
  EXPECT_EQ(sub.status, 0);
  EXPECT_NE(sub.out.find("--strict"), std::string::npos);
  EXPECT_EQ(itplan("").status, 2);          // no command
  EXPECT_EQ(itplan("validate").status, 2);  // no scenario
  EXPECT_EQ(itplan("validate --bogus x.yaml").status, 2);
  EXPECT_EQ(itplan("frobnicate").status, 2);
  EXPECT_EQ(itplan("--version").out, "itplan 0.1.0\n");
}

}  // namespace
}  // namespace itplan::test

namespace itplan::test {
namespace {

std::string without_timings(const std::string& json) {
  // Drop the lines of the timing figures in "stats" (keys ending in _s).
  std::string out, line;
  std::istringstream in(json);
  while (std::getline(in, line))
    if (line.find("_s\":") == std::string::npos) out += line + "\n";
  return out;
}

TEST(CliPlan, RiverIsSolvedAndSummarised) {
  const auto dir = temp_path("itplan-cli-plan-river");
  fs::remove_all(dir);
  const CommandRun r = itplan("plan " + kExamples + "river.yaml --out " + dir.string() + " --graphml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("river: solved (seed 7)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 subtask(s), 2 hand-off(s)"), std::string::npos);
  EXPECT_NE(r.out.find("1. truck1 (truck)"), std::string::npos);
  EXPECT_NE(r.out.find("2. boat1 (boat)"), std::string::npos);
  EXPECT_NE(r.out.find("3. truck2 (truck)"), std::string::npos);
  EXPECT_NE(r.out.find("time: templates"), std::string::npos);
  EXPECT_NE(r.out.find("makespan "), std::string::npos) << r.out;
  for (const char* robot : {"truck1: busy ", "truck2: busy ", "boat1: busy "})
    EXPECT_NE(r.out.find(robot), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "plan.json"));
  EXPECT_TRUE(fs::exists(dir / "roadmap.graphml"));
  EXPECT_FALSE(fs::exists(dir / "plan.json.partial"));
  fs::remove_all(dir);
}

// docs/tutorial.md, as a reader would type it: its YAML blocks in order
// make a scenario that plans as the page shows.
TEST(CliReadme, TheTutorialsScenarioPlansAsShown) {
  const std::string section = slurp(std::string(source_dir()) + "/docs/tutorial.md");
  ASSERT_EQ(section.rfind("# Tutorial", 0), 0u);
  std::string yaml;
  for (auto at = section.find("```yaml\n"); at != std::string::npos; at = section.find("```yaml\n", at)) {
    const auto end = section.find("```\n", at + 8);
    yaml += section.substr(at + 8, end - at - 8);
    at = end;
  }
  const std::string file = write_temp("itplan-island.yaml", yaml);
  EXPECT_EQ(itplan("validate " + file).status, 0);
  const auto dir = temp_path("itplan-island");
  const CommandRun r = itplan("plan " + file + " --out " + dir.string() + " --svg");
  EXPECT_EQ(r.status, 0) << r.err;
  // Every line the page shows of the output.
  const auto shown = section.find("```\nisland: solved");
  ASSERT_NE(shown, std::string::npos);
  std::istringstream lines(section.substr(shown + 4, section.find("```", shown + 4) - shown - 4));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    EXPECT_NE(r.out.find(line), std::string::npos) << "docs/tutorial.md shows: " << line << "\ngot:\n" << r.out;
  }
  EXPECT_TRUE(fs::exists(dir / "plan.svg") && fs::exists(dir / "timeline.svg"));
  fs::remove_all(dir);
}

// After step 1 of the tutorial (the world alone), validate says what the page says it says.
TEST(CliReadme, TheTutorialsFirstStepValidatesAsShown) {
  const std::string readme = slurp(std::string(source_dir()) + "/docs/tutorial.md");
  const auto from = readme.find("# Tutorial");
  const auto first = readme.find("```yaml\n", from);
  ASSERT_NE(first, std::string::npos);
  const std::string yaml = readme.substr(first + 8, readme.find("```\n", first + 8) - first - 8);
  const std::string file = write_temp("island.yaml", yaml);
  const CommandRun r = itplan("validate " + file);
  EXPECT_EQ(r.status, 2);
  const auto shown = readme.find("```\nisland.yaml:1:1: error:", from);
  ASSERT_NE(shown, std::string::npos);
  std::istringstream lines(readme.substr(shown + 4, readme.find("```", shown + 4) - shown - 4));
  int checked = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    // The page names the file as the reader wrote it; the test's lies in the temporary folder.
    EXPECT_NE((r.err + r.out).find(line.substr(std::string("island.yaml").size())), std::string::npos)
        << "docs/tutorial.md shows: " << line << "\ngot:\n"
        << r.err << r.out;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(CliReadme, TheQuickStartShowsWhatPlanPrints) {
  const std::string readme = slurp(std::string(source_dir()) + "/README.md");
  const auto shown = readme.find("```\nriver: solved");
  ASSERT_NE(shown, std::string::npos);
  const auto dir = temp_path("itplan-quick-start");
  const CommandRun r = itplan("plan " + kExamples + "river.yaml --out " + dir.string() + " --graphml --svg --png");
  EXPECT_EQ(r.status, 0) << r.err;
  std::istringstream lines(readme.substr(shown + 4, readme.find("```", shown + 4) - shown - 4));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line.rfind("time:", 0) == 0 || line.rfind("wrote", 0) == 0) continue;  // timings, paths
    EXPECT_NE(r.out.find(line), std::string::npos) << "README shows: " << line << "\ngot:\n" << r.out;
  }
  fs::remove_all(dir);
}

// The README's scenario in 16 lines plans as its text says: truck, boat, truck, two hand-offs.
TEST(CliReadme, TheShortScenarioPlansAsSaid) {
  const std::string readme = slurp(std::string(source_dir()) + "/README.md");
  const auto from = readme.find("## A scenario in 16 lines");
  ASSERT_NE(from, std::string::npos);
  const auto at = readme.find("```yaml\n", from);
  const std::string yaml = readme.substr(at + 8, readme.find("```\n", at + 8) - at - 8);
  EXPECT_EQ(std::count(yaml.begin(), yaml.end(), '\n'), 16);
  const std::string file = write_temp("mini.yaml", yaml);
  const auto dir = temp_path("itplan-mini");
  const CommandRun r = itplan("plan " + file + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("task crate: cost"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 subtask(s), 2 hand-off(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1. t1 (truck)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2. b1 (boat)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3. t2 (truck)"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// The baseline is Method::ffrob in the library and `tmp` in files; `--method ffrob` is the same run.
// A repeatable option takes one value each time: the scenario after it is the scenario.
TEST(CliPlan, RepeatableOptionsBeforeTheScenarioLeaveItTheScenario) {
  const auto dir = temp_path("itplan-repeatable");
  const std::string csv = (dir / "t.csv").string();
  fs::remove_all(dir);
  const CommandRun r =
      itplan("plan --export " + csv + " --param samples=300 " + kExamples + "river.yaml --out " + dir.string() + " -q");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "plan.json"));
  EXPECT_TRUE(fs::exists(csv));
  fs::remove_all(dir);
}

TEST(CliPlan, FfrobIsAnotherNameOfTheBaseline) {
  const auto a = temp_path("itplan-method-tmp"), b = temp_path("itplan-method-ffrob");
  ASSERT_EQ(itplan("plan " + kExamples + "river.yaml --method tmp --out " + a.string()).status, 0);
  ASSERT_EQ(itplan("plan " + kExamples + "river.yaml --method ffrob --out " + b.string()).status, 0);
  const auto plan = untimed(nlohmann::json::parse(slurp(a / "plan.json")));
  EXPECT_EQ(plan["method"], "tmp");
  EXPECT_EQ(plan, untimed(nlohmann::json::parse(slurp(b / "plan.json"))));
  fs::remove_all(a);
  fs::remove_all(b);
}

// --param NAME=VALUE is the scenario's planner.NAME, as the method registry declares it.
TEST(CliPlan, AParamIsTheScenariosPlannerKey) {
  std::string text = slurp(kExamples + "harbour.yaml");
  const auto at = text.find("  samples: 500\n");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 15, "  samples: 300\n  insertion: order\n");
  const std::string edited = write_temp("harbour-edited.yaml", text);
  const auto a = temp_path("itplan-param"), b = temp_path("itplan-param-file"), c = temp_path("itplan-param-none");
  ASSERT_EQ(itplan("plan " + kExamples + "harbour.yaml --param samples=300 --param insertion=order --out " + a.string())
                .status,
            0);
  ASSERT_EQ(itplan("plan " + edited + " --out " + b.string()).status, 0);
  ASSERT_EQ(itplan("plan " + kExamples + "harbour.yaml --out " + c.string()).status, 0);
  const auto with_param = untimed(nlohmann::json::parse(slurp(a / "plan.json")));
  EXPECT_EQ(with_param, untimed(nlohmann::json::parse(slurp(b / "plan.json"))));
  EXPECT_NE(with_param, untimed(nlohmann::json::parse(slurp(c / "plan.json"))));
  // Refused before anything is written: out of range, another method's, unknown, across limits.
  for (const std::string& bad :
       {std::string("--param samples=0"), std::string("--method tmp --param insertion=order"),
        std::string("--param rewiring=1"), std::string("--param k=1000 --param samples=100000"),
        std::string("--param samples")}) {
    fs::remove_all(a);
    const CommandRun r = itplan("plan " + kExamples + "harbour.yaml " + bad + " --out " + a.string());
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err.rfind("itplan: --param: ", 0), 0u) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(a / "plan.json")) << bad;
  }
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(CliMethods, ListsEveryRegisteredMethodWithItsParametersAndDefaults) {
  const CommandRun r = itplan("methods");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("it: Interaction Templates", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\ntmp (also ffrob): the FFRob-style"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  improvement.iterations (integer, 0 to 10000, default 8): "), std::string::npos);
  EXPECT_NE(r.out.find("  insertion (choice, regret | order, default regret): "), std::string::npos);
  // The baseline's own list ends the output: its line and the roadmap's five.
  const std::string tail = r.out.substr(r.out.find("\ntmp ") + 1);
  EXPECT_EQ(std::count(tail.begin(), tail.end(), '\n'), 1 + 5);
  EXPECT_EQ(tail.find("insertion"), std::string::npos);
}

TEST(CliPlan, QuietByDefaultTalkativeWithVerbose) {
  const auto dir = temp_path("itplan-cli-plan-verbose");
  const CommandRun quiet = itplan("plan " + kExamples + "river.yaml --out " + dir.string());
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");  // not a terminal: no progress either
  const CommandRun verbose = itplan("-v plan " + kExamples + "river.yaml --out " + dir.string());
  EXPECT_NE(verbose.err.find("itplan: info: built 1 template(s) and the combined roadmap"), std::string::npos)
      << verbose.err;
  EXPECT_NE(verbose.err.find("itplan: info: task package: solved"), std::string::npos);
  EXPECT_EQ(verbose.err.find("debug"), std::string::npos);
  EXPECT_NE(itplan("-vv plan " + kExamples + "river.yaml --out " + dir.string()).err.find("debug: schedule: 5 legs"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(CliPlan, TimeLimitGivesTimeoutAndExitFour) {
  const auto dir = temp_path("itplan-cli-plan-timeout");
  fs::remove_all(dir);
  // A large roadmap cannot be built in a microsecond.
  const CommandRun r = itplan("plan " + kExamples + "river.yaml --out " + dir.string() + " --time-limit 0.000001");
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_NE(r.out.find("river: timeout"), std::string::npos) << r.out;
  const std::string plan = slurp(dir / "plan.json");
  EXPECT_NE(plan.find("\"status\": \"timeout\""), std::string::npos) << plan;
  EXPECT_NE(r.err.find("the time limit ran out"), std::string::npos) << r.err;
  // A generous limit changes nothing.
  const CommandRun ok = itplan("plan " + kExamples + "river.yaml --out " + dir.string() + " --time-limit 600");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(itplan("plan " + kExamples + "river.yaml --out " + dir.string() + " --time-limit -1").status, 2);
  fs::remove_all(dir);
}

TEST(CliPlan, TimeLimitRunningOutWhilePlacingStillWritesPlanJson) {
  const auto dir = temp_path("itplan-cli-place-timeout");
  fs::remove_all(dir);
  // Automatic placement evaluates thousands of candidates: not in a microsecond.
  const CommandRun r =
      itplan("plan " + kExamples + "river-auto.yaml --out " + dir.string() + " --svg --time-limit 0.000001");
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("the time limit ran out while placing templates"), std::string::npos) << r.err;
  const auto plan = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_EQ(plan["status"], "timeout");
  ASSERT_FALSE(plan["tasks"].empty());
  for (const auto& t : plan["tasks"]) {
    EXPECT_EQ(t["status"], "timeout") << t;
    EXPECT_TRUE(t["subtasks"].empty()) << t;
  }
  EXPECT_TRUE(plan["placements"].empty()) << plan["placements"];  // river-auto's are all automatic
  EXPECT_TRUE(fs::exists(dir / "plan.svg"));
  fs::remove_all(dir);
}

TEST(CliRender, ABrokenPlanIsBadInputAtItsLineAndColumn) {
  const std::string plan =
      write_temp("itplan-broken-plan.json",
                 "{\"format\": \"itplan-plan\", \"tasks\": [\n  {\"task\": \"nowhere\", \"subtasks\": []}]}\n");
  const std::string out = temp_path("itplan-broken-plan.svg").string();
  fs::remove(out);
  const CommandRun r = itplan("render " + kExamples + "river.yaml --plan " + plan + " --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(plan + ":2:12: error: tasks[0].task: task 'nowhere' is not in the scenario"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  const std::string not_json = write_temp("itplan-not-json.json", "{\"format\": \n  [1, 2,]}");
  const CommandRun bad = itplan("render " + kExamples + "river.yaml --plan " + not_json + " --out " + out);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(not_json + ":2:9: error: expected plan.json (JSON)"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out));
  // A number no double holds (the fuzzer's first finding: an uncaught exception).
  const std::string huge = write_temp("itplan-huge-number.json", "{\"format\": \"itplan-plan\", \"x\": 1e99999}");
  const CommandRun overflow = itplan("render " + kExamples + "river.yaml --plan " + huge + " --out " + out);
  EXPECT_EQ(overflow.status, 2) << overflow.err;
  EXPECT_NE(overflow.err.find("number overflow"), std::string::npos) << overflow.err;
  EXPECT_FALSE(fs::exists(out));
}

// A plan of a scenario with `auto:` placements is drawn with the placements
// it was planned with: the same picture as `plan --svg` made, byte for byte.
TEST(CliRender, APlanOfAutomaticPlacementsIsDrawnWithThePlacementsItWasPlannedWith) {
  const auto dir = temp_path("itplan-render-auto");
  fs::remove_all(dir);
  ASSERT_EQ(itplan("plan " + kExamples + "river-auto.yaml --svg --no-roadmap --out " + dir.string()).status, 0);
  const std::string plan = (dir / "plan.json").string(), out = (dir / "again.svg").string();
  const CommandRun r = itplan("render " + kExamples + "river-auto.yaml --plan " + plan + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(plan + ": drawn with the plan's 2 placements (the scenario's automatic ones as resolved for "
                              "the plan)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(out), slurp(dir / "plan.svg"));
  const std::string viewer = (dir / "again.html").string();
  EXPECT_EQ(itplan("render " + kExamples + "river-auto.yaml --plan " + plan + " --out " + viewer).status, 0);
  EXPECT_TRUE(fs::exists(viewer));
  // A placement the scenario cannot have is bad input at its place.
  std::string text = slurp(plan);
  const auto at = text.find("\"template\": \"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 13, "no-such-");
  const std::string wrong = (dir / "wrong.json").string();
  std::ofstream(wrong) << text;
  const std::string refused = (dir / "refused.svg").string();
  const CommandRun bad = itplan("render " + kExamples + "river-auto.yaml --plan " + wrong + " --out " + refused);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("placements[0].template: template 'no-such-dock' is not in the scenario"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(refused));
  fs::remove_all(dir);
}

// A world alone (as `itplan import-map` writes one) is drawn to be looked
// at; planning it still asks for the fleet.
TEST(CliRender, AWorldAloneIsDrawnAndPlanningItAsksForTheFleet) {
  const std::string world =
      write_temp("itplan-world-alone.yaml",
                 "version: 1\nname: quay\nworld:\n  bounds: [0, 0, 100, 60]\n  default_terrain: land\n"
                 "  obstacles:\n    - polygon: [[30, 10], [36, 10], [36, 22], [30, 22]]\n");
  const std::string out = temp_path("itplan-world-alone.svg").string();
  fs::remove(out);
  const CommandRun r = itplan("render " + world + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(out);
  EXPECT_NE(svg.find("class=\"terrain\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"obstacle\""), std::string::npos);
  EXPECT_EQ(svg.find("class=\"robot\""), std::string::npos);
  const CommandRun plan = itplan("plan " + world + " --out " + temp_path("itplan-world-alone").string());
  EXPECT_EQ(plan.status, 2);
  EXPECT_NE(plan.err.find(world + ":1:1: error: missing key 'agent_types'"), std::string::npos) << plan.err;
  // Half a fleet is no world alone: its robots' types are missing.
  const std::string half = write_temp("itplan-world-half.yaml",
                                      "version: 1\nworld:\n  bounds: [0, 0, 10, 10]\n"
                                      "  default_terrain: land\nrobots: []\n");
  const CommandRun refused = itplan("render " + half + " --out " + out);
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("missing key 'agent_types'"), std::string::npos) << refused.err;
  fs::remove(out);
  EXPECT_NE(itplan("render --help").out.find("HTML viewer"), std::string::npos);
}

TEST(CliPlan, SameSeedSamePlanJsonApartFromTimings) {
  const auto a = temp_path("itplan-cli-plan-a");
  const auto b = temp_path("itplan-cli-plan-b");
  ASSERT_EQ(itplan("plan " + kExamples + "lake.yaml --seed 3 --out " + a.string()).status, 0);
  ASSERT_EQ(itplan("plan " + kExamples + "lake.yaml --seed 3 --out " + b.string()).status, 0);
  const std::string ja = slurp(a / "plan.json"), jb = slurp(b / "plan.json");
  EXPECT_NE(ja.find("\"seed\": 3,"), std::string::npos);
  EXPECT_EQ(without_timings(ja), without_timings(jb));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(CliPlan, BadInputWritesNothing) {
  const auto dir = temp_path("itplan-cli-plan-bad");
  fs::remove_all(dir);
  const std::string file = write_temp("itplan-cli-plan-bad.yaml", with_line(14, "    speed: 0"));
  const CommandRun r = itplan("plan " + file + " --out " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(":14:12: error:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(file);
}

TEST(CliPlan, RiverWithoutBoatIsInfeasible) {
  std::string text = slurp(kExamples + "river.yaml");
  text.erase(text.find("  - {name: boat1"),
             text.find('\n', text.find("  - {name: boat1")) - text.find("  - {name: boat1") + 1);
  const std::string file = write_temp("itplan-cli-noboat.yaml", text);
  const auto dir = temp_path("itplan-cli-plan-noboat");
  const CommandRun r = itplan("plan " + file + " --out " + dir.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("task 'package': no chain of roadmaps"), std::string::npos) << r.err;
  // Said once: stdout lists the task's status, stderr why.
  EXPECT_EQ(r.out.find("no chain of roadmaps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("task package: infeasible (why: on stderr)"), std::string::npos) << r.out;
  const std::string json = slurp(dir / "plan.json");
  EXPECT_NE(json.find("\"status\": \"infeasible\""), std::string::npos);
  EXPECT_NE(json.find("\"subtasks\": []"), std::string::npos);
  fs::remove_all(dir);
  fs::remove(file);
}

}  // namespace
}  // namespace itplan::test

namespace itplan::test {
namespace {

TEST(CliPlan, TemplateThatCannotBeBuiltIsReportedAtItsParticipant) {
  // The truck would start where the boat stands at its goal.
  std::string text = slurp(kExamples + "river.yaml");
  const std::string from = "{type: truck, start: [-8, 0, 0],      goal: [-1.8, 0, 0]}";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "{type: truck, start: [2.0, 0, 0],     goal: [-1.8, 0, 0]}");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const int column = static_cast<int>(at - text.rfind('\n', at));
  const std::string file = write_temp("itplan-cli-template.yaml", text);
  const auto dir = temp_path("itplan-cli-plan-template");
  fs::remove_all(dir);
  const CommandRun r = itplan("plan " + file + " --out " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       ": error: templates.dock.participants[0]: template 'dock': participant 0 (truck): its start"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(file);
}

}  // namespace
}  // namespace itplan::test
