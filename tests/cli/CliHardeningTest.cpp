// What the command line does with hostile input and a hostile machine
// (the adversarial campaign): a full disk, time limits beyond the clock's range, plan.json
// tampered with or nested without end, a car's resolution that would write
// gigabytes. Each failed (exit 3, a crash, a timeout at once, a 339 MB
// plan) before its fix.
#include "support/Command.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

namespace itplan::test {
namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fresh_temp_dir(name);
  fs::create_directories(dir);
  return dir;
}

bool has_partial(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().string().ends_with(".partial")) return true;
  return false;
}

// itplan with files limited to `kib` KiB: a write beyond fails with EFBIG as
// on a full disk (SIGXFSZ ignored, as a shell's trap leaves it for the program).
CommandRun itplan_on_a_small_disk(const std::string& args, int kib) {
  return run_command("bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(kib) + "; exec " + itplan_exe() + " " +
                     args + "\"");
}

TEST(CliHardening, AFullDiskIsBadOutputWithItsReasonAndLeavesNoPartialFile) {
  const fs::path dir = fresh_dir("itplan-small-disk");
  const CommandRun plan = itplan_on_a_small_disk("plan " + kRiver + " --out " + (dir / "run").string(), 4);
  EXPECT_EQ(plan.status, 2) << plan.err;
  EXPECT_NE(plan.err.find("cannot write '" + (dir / "run" / "plan.json").string() + "': File too large"),
            std::string::npos)
      << plan.err;
  // An island of 1,000 points: some 30 KB of scenario.
  std::string ring;
  for (int i = 0; i <= 1000; ++i) {
    const double a = 2 * 3.14159265358979 * (i % 1000) / 1000;
    ring += (i ? ", [" : "[") + std::to_string(0.01 * std::cos(a)) + ", " + std::to_string(0.01 * std::sin(a)) + "]";
  }
  const std::string island = write_temp(
      "itplan-round-island.geojson", R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": )"
                                     R"({}, "geometry": {"type": "Polygon", "coordinates": [[)" +
                                         ring + "]]}}]}");
  const CommandRun map = itplan_on_a_small_disk("import-map " + island + " --out " + (dir / "nyc.yaml").string(), 4);
  EXPECT_EQ(map.status, 2) << map.err;
  EXPECT_NE(map.err.find("File too large"), std::string::npos) << map.err;
  EXPECT_FALSE(fs::exists(dir / "nyc.yaml"));
  EXPECT_FALSE(has_partial(dir));
  fs::remove_all(dir);
}

TEST(CliHardening, ATimeLimitBeyondTheClocksRangeIsNoLimit) {
  const fs::path dir = fresh_dir("itplan-long-limit");
  for (const std::string limit : {"9.3e9", "1e300"}) {
    const CommandRun r = itplan("plan " + kRiver + " --out " + dir.string() + " --time-limit " + limit);
    EXPECT_EQ(r.status, 0) << limit << "\n" << r.err;
    EXPECT_NE(r.out.find("river: solved"), std::string::npos) << r.out;
    const CommandRun bench =
        itplan("bench " + kRiver + " --trials 2 --time-limit " + limit + " --out " + (dir / "b.csv").string());
    EXPECT_EQ(bench.status, 0) << bench.err;
    EXPECT_EQ(slurp(dir / "b.csv").find("timeout"), std::string::npos) << slurp(dir / "b.csv");
  }
  fs::remove_all(dir);
}

class RenderTampered : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("itplan-render-tampered");
    ASSERT_EQ(itplan("plan " + kRiver + " --out " + (dir_ / "run").string()).status, 0);
    plan_ = nlohmann::json::parse(slurp(dir_ / "run" / "plan.json"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // render of `text` as plan.json: the status and standard error.
  CommandRun render(const std::string& text, const std::string& out) {
    const std::string file = (dir_ / "tampered.json").string();
    std::ofstream(file) << text;
    return itplan("render " + kRiver + " --plan " + file + " --out " + (dir_ / out).string());
  }

  fs::path dir_;
  nlohmann::json plan_;
};

TEST_F(RenderTampered, APlanNestedWithoutEndIsRefusedWhereItGoesTooDeep) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string text = plan_.dump(1);
  text.insert(text.rfind('}'), ",\n\"extra\": " + deep + "\n");
  for (const std::string out : {"v.html", "v.svg"}) {
    const CommandRun r = render(text, out);
    EXPECT_EQ(r.status, 2) << out << "\n" << r.err;
    EXPECT_NE(r.err.find("expected plan.json, found values nested more than 64 levels deep"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir_ / out));
  }
}

TEST_F(RenderTampered, TamperedScheduleValuesAreBadInputAtTheirLine) {
  struct Case {
    std::function<void(nlohmann::json&)> tamper;
    std::string path, message;
  };
  const auto handoff = [](nlohmann::json& p) -> nlohmann::json& {
    for (auto& e : p["schedule"]["events"])
      if (e["event"] == "handoff") return e;
    throw std::runtime_error("no hand-off in the river's plan");
  };
  for (const Case& c : std::vector<Case>{
           {[](nlohmann::json& p) { p["schedule"]["makespan"] = nullptr; }, "schedule.makespan",
            "expected a number of seconds"},
           {[](nlohmann::json& p) { p["schedule"]["makespan"] = "soon"; }, "schedule.makespan",
            "expected a number of seconds"},
           {[&](nlohmann::json& p) { handoff(p)["duration"] = "4"; }, ".duration", "expected a number of seconds"},
           {[&](nlohmann::json& p) { handoff(p)["to"] = "nobody"; }, ".to",
            "expected the name of a robot of the scenario"},
       }) {
    nlohmann::json p = plan_;
    c.tamper(p);
    const std::string text = p.dump(2);
    const CommandRun r = render(text, "v.html");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    // Located at the value's own line, not at 1:1.
    EXPECT_EQ(r.err.find("tampered.json:1:1:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "v.html"));
  }
}

TEST(CliHardening, ACarsResolutionIsBoundSoThatItsPathsStaySmall) {
  const std::string text = slurp(kExamples + "river-turning.yaml");
  const std::string fine = "resolution: 0.00005";
  std::string scenario = text;
  scenario.replace(scenario.find("resolution: 0.1"), std::string("resolution: 0.1").size(), fine);
  const std::string file = write_temp("itplan-fine-car.yaml", scenario);
  const CommandRun r = itplan("validate " + file);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("planner.resolution: resolution 5e-05 is too fine for agent type"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a resolution of 0.001166190379 m or more"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace itplan::test
