// `itplan place`, and `itplan plan` on automatic placements, as a user runs them.
#include "support/Command.hpp"
#include "support/PlanChecker.hpp"

#include <itplan/io/ScenarioLoader.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

std::string creek() {
  // The boat's interaction pose 9 m into a river 6 m wide: the dock fits nowhere.
  std::string text = slurp(kExamples + "river-auto.yaml");
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  swap("[[45, 0], [55, 0], [55, 60], [45, 60]]", "[[45, 0], [51, 0], [51, 60], [45, 60]]");
  swap("goal: [2.0, 0, 3.14159]", "goal: [9.0, 0, 3.14159]");
  swap("start: [8, 0, 3.14159]", "start: [12, 0, 3.14159]");
  return text;
}

TEST(CliPlace, WritesAScenarioThatLoadsAndPlansAsItIs) {
  const fs::path placed = temp_path("itplan-placed.yaml");
  fs::remove(placed);
  const CommandRun r = itplan("place " + kExamples + "river-auto.yaml --out " + placed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("river-auto: placed 2 placement(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("planned: 1 of 1 task(s) solved"), std::string::npos) << r.out;
  const std::string text = slurp(placed);
  EXPECT_EQ(text.find("auto:"), std::string::npos);
  EXPECT_EQ(itplan("validate " + placed.string() + " --strict").status, 0);

  // `plan` on the automatic scenario resolves it the same way: the same tasks as planning the written file.
  const fs::path a = temp_path("itplan-plan-auto");
  const fs::path b = temp_path("itplan-plan-placed");
  const CommandRun automatic = itplan("plan " + kExamples + "river-auto.yaml --out " + a.string());
  ASSERT_EQ(automatic.status, 0);
  const CommandRun resolved = itplan("plan " + placed.string() + " --out " + b.string());
  ASSERT_EQ(resolved.status, 0);
  // The time it prints counts the placing, which comes first; a scenario placed already has none.
  EXPECT_NE(automatic.out.find("time: placement "), std::string::npos) << automatic.out;
  EXPECT_NE(resolved.out.find("time: templates "), std::string::npos) << resolved.out;
  const auto ja = nlohmann::json::parse(slurp(a / "plan.json"));
  const auto jb = nlohmann::json::parse(slurp(b / "plan.json"));
  EXPECT_EQ(ja["tasks"], jb["tasks"]);
  EXPECT_EQ(ja["placements"], jb["placements"]);
  ASSERT_EQ(ja["placements"].size(), 2u);
  // And the independent checker accepts it against the written scenario.
  const io::LoadedScenario loaded = io::load_scenario_file(placed);
  const CheckReport check = check_plan(loaded.scenario, loaded.free_spaces, ja);
  EXPECT_TRUE(check.ok()) << check.str();
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(placed);
}

TEST(CliPlace, SampledTasksPlaceForTrafficNotKnownYet) {
  const fs::path placed = temp_path("itplan-placed-sampled.yaml");
  const CommandRun r =
      itplan("place " + kExamples + "river-auto.yaml --sampled-tasks 12 --seed 3 --out " + placed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("over 12 sampled task pairs"), std::string::npos) << r.out;
  EXPECT_EQ(itplan("validate " + placed.string()).status, 0);
  fs::remove(placed);
}

TEST(CliPlace, NoBoundaryNamesTheTemplateAndThePlacement) {
  // Walls along both banks: no land touches the water anywhere.
  std::string text = slurp(kExamples + "river-auto.yaml");
  const std::string walls =
      "    - polygon: [[44, 0], [46, 0], [46, 60], [44, 60]]\n"
      "    - polygon: [[54, 0], [56, 0], [56, 60], [54, 60]]\n";
  text.insert(text.find("    - polygon: [[20, 20]"), walls);
  const std::string scenario = write_temp("itplan-walled.yaml", text);
  const fs::path placed = temp_path("itplan-walled-placed.yaml");
  fs::remove(placed);
  const CommandRun r = itplan("place " + scenario + " --out " + placed.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("itplan-walled.yaml:45:28: error: placements[0].auto: template 'dock' has nowhere to go: the "
                       "world has no boundary from land into water (no region of land, obstacles cut out, meets one "
                       "of water)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(placed));
}

TEST(CliPlace, NowhereToStandIsInfeasibleAndWritesNothing) {
  const std::string scenario = write_temp("itplan-creek.yaml", creek());
  const fs::path placed = temp_path("itplan-creek-placed.yaml");
  fs::remove(placed);
  const CommandRun r = itplan("place " + scenario + " --out " + placed.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("itplan-creek.yaml:43:28: error: placements[0].auto: template 'dock' fits nowhere along the "
                       "boundary from land into water"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(placed));
  const fs::path dir = temp_path("itplan-creek-plan");
  fs::remove_all(dir);
  EXPECT_EQ(itplan("plan " + scenario + " --out " + dir.string()).status, 1);
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
}

TEST(CliPlace, BadCommandLinesAreBadInput) {
  EXPECT_EQ(itplan("place " + kExamples + "river-auto.yaml").status, 2);  // --out is required
  EXPECT_EQ(itplan("place " + kExamples + "river-auto.yaml --sampled-tasks 0 --out x.yaml").status, 2);
  EXPECT_EQ(itplan("place no-such-file.yaml --out x.yaml").status, 2);
}

}  // namespace
}  // namespace itplan::test
