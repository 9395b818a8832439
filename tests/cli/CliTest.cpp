// The itplan command as a user runs it: output, messages and exit statuses.
#include "support/ScenarioText.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace itplan::test {
namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

CommandRun itplan(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("itplan-cli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(ITPLAN_EXE) + " " + args + " >" + (dir / "out").string() + " 2>" +
                          (dir / "err").string();
  const int raw = std::system(cmd.c_str());
  CommandRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  fs::remove_all(dir);
  return r;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

const std::string kExamples = std::string(ITPLAN_SOURCE_DIR) + "/examples/";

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
}

TEST(Cli, BadInputListsEveryProblemAndExitsWithTwo) {
  std::string text = with_line(14, "    speed: -1");
  text = with_line(21, "  - {name: boat1, type: boat, start: [30, 50, 1.5708]}", text);
  const std::string file = write_temp("itplan-cli-bad.yaml", text);
  const CommandRun r = itplan("validate " + file);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file + ":14:12: error: agent_types.truck.speed: expected a positive speed, found -1"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find(file + ":21:" + std::to_string(column_of(text, 21, "[30")) + ": error: robots[1].start:"),
            std::string::npos) << r.err;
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
  EXPECT_EQ(itplan("").status, 2);                       // no command
  EXPECT_EQ(itplan("validate").status, 2);               // no scenario
  EXPECT_EQ(itplan("validate --bogus x.yaml").status, 2);
  EXPECT_EQ(itplan("frobnicate").status, 2);
  EXPECT_EQ(itplan("--version").out, "itplan 0.1.0\n");
}

}  // namespace
}  // namespace itplan::test
