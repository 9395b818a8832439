// What the command line refuses before it works (values the file would
// refuse, output paths that cannot be written), and what a run leaves in its
// output folder: its own files only, never a `*.partial`.
#include "support/Command.hpp"
#include "support/ScenarioText.hpp"

#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <thread>

namespace itplan::test {
namespace {

TEST(CliOutput, SeedsAndTimeLimitsTheFileWouldRefuseAreBadInput) {
  const fs::path dir = fresh_temp_dir("itplan-cli-values");
  for (const std::string& command : {"plan " + kRiver + " --out " + dir.string(),
                                     "bench " + kRiver + " --trials 1 --out " + (dir / "b.csv").string(),
                                     "place " + kExamples + "river-auto.yaml --out " + (dir / "p.yaml").string()}) {
    const CommandRun negative = itplan(command + " --seed -5");
    EXPECT_EQ(negative.status, 2) << command;
    EXPECT_NE(negative.err.find("--seed: expected a non-negative integer, found '-5'"), std::string::npos)
        << negative.err;
    const CommandRun huge = itplan(command + " --seed 99999999999999999999");
    EXPECT_EQ(huge.status, 2);
    EXPECT_NE(huge.err.find("--seed: expected an integer from 0 to 18446744073709551615, found 99999999999999999999"),
              std::string::npos)
        << huge.err;
    for (const char* limit : {"nan", "inf", "-1", "0", "1s"}) {
      const CommandRun r = itplan(command + " --time-limit " + limit);
      EXPECT_EQ(r.status, 2) << command << " " << limit;
      EXPECT_NE(r.err.find(std::string("--time-limit: expected a number of seconds above 0, found '") + limit + "'"),
                std::string::npos)
          << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir));
  // The largest seed is a seed like any other.
  EXPECT_EQ(itplan("plan " + kRiver + " --out " + dir.string() + " --seed 18446744073709551615").status, 0);
  fs::remove_all(dir);
}

TEST(CliOutput, OutputPathsThatCannotBeWrittenAreBadInput) {
  const fs::path dir = fresh_temp_dir("itplan-cli-paths");
  fs::create_directories(dir);
  const fs::path file = dir / "a-file";
  std::ofstream(file) << "x";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {"plan " + kRiver + " --out " + (file / "sub").string(),
       "--out: '" + (file / "sub").string() + "' cannot be made: '" + file.string() + "' is a file, not a folder"},
      {"plan " + kRiver + " --out " + file.string(), "--out: '" + file.string() + "' is a file, not a folder"},
      {"plan " + kRiver + " --out ''", "--out: expected a folder, found an empty path"},
      {"render " + kRiver + " --out " + (file / "r.svg").string(), "is a file, not a folder"},
      {"render " + kRiver + " --out " + (dir / "r.pdf").string(),
       "--out: expected a file ending in .svg, .png or .html, found '" + (dir / "r.pdf").string() + "'"},
      {"render " + kRiver + " --out " + dir.string() + "/", "expected a file ending in"},
      {"render " + kRiver + " --out " + (dir / "v.html").string(), "plays a schedule: give it --plan plan.json"},
      {"render " + kRiver + " --out " + (dir / "x.svg").string() + " --plan " + dir.string(), ""},
      {"validate " + kRiver + " --render " + (dir / "v.jpg").string(), "--render: expected a file ending in"},
      {"place " + kExamples + "river-auto.yaml --out " + dir.string(), "is a folder, expected a file"},
      {"bench " + kRiver + " --trials 1 --out " + (file / "b.csv").string(), "is a file, not a folder"},
  };
  for (const auto& c : cases) {
    const CommandRun r = itplan(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  // Nothing but the file the test made.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(CliOutput, ARunLeavesOnlyItsOwnFilesInTheFolder) {
  const fs::path dir = fresh_temp_dir("itplan-cli-stale");
  ASSERT_EQ(itplan("plan " + kRiver + " --out " + dir.string() + " --graphml --svg").status, 0);
  ASSERT_TRUE(fs::exists(dir / "roadmap.graphml"));
  std::ofstream(dir / "notes.txt") << "mine";
  std::ofstream(dir / "plan.json.partial") << "left by a killed run";
  ASSERT_EQ(itplan("plan " + kRiver + " --out " + dir.string()).status, 0);
  EXPECT_TRUE(fs::exists(dir / "plan.json"));
  for (const char* gone : {"roadmap.graphml", "plan.svg", "timeline.svg", "plan.json.partial"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // not a file itplan writes

  // A folder where the run writes a file is refused before any work.
  fs::create_directories(dir / "timeline.svg");
  const CommandRun blocked = itplan("plan " + kRiver + " --out " + dir.string() + " --svg");
  EXPECT_EQ(blocked.status, 2);
  EXPECT_NE(blocked.err.find("timeline.svg' is a folder, where the run writes a file"), std::string::npos)
      << blocked.err;
  fs::remove(dir / "timeline.svg");

  // A failed run leaves no plan.json of an earlier one to be mistaken for its own.
  const std::string bad = write_temp("itplan-cli-stale-bad.yaml", with_line(14, "    speed: -1"));
  EXPECT_EQ(itplan("plan " + bad + " --out " + dir.string()).status, 2);
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  fs::remove_all(dir);
}

TEST(CliOutput, InvalidUtf8IsBadInputAndMakesNoFolder) {
  const fs::path dir = fresh_temp_dir("itplan-cli-utf8");
  const std::string file =
      write_temp("itplan-cli-utf8.yaml", with_line(20, "  - {name: tr\xff, type: truck, start: [10, 30, 0]}"));
  const CommandRun r = itplan("plan " + file + " --out " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file + ":20:14: error: expected UTF-8 text, found the byte 0xFF"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CliOutput, VerboseAfterTheCommandIsAccepted) {
  const fs::path dir = fresh_temp_dir("itplan-cli-verbose");
  const CommandRun r = itplan("plan " + kRiver + " --out " + dir.string() + " -v");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("info: task package: solved"), std::string::npos) << r.err;
  const CommandRun quiet = itplan("validate " + kRiver + " -q");
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  fs::remove_all(dir);
}

TEST(CliOutput, ValidateBuildsTheTemplates) {
  // The truck's way in starts on the boat's interaction pose: the template cannot be built.
  std::string text = slurp(kRiver);
  text.replace(text.find("start: [-8, 0, 0]"), 17, "start: [2.5, 0, 0]");
  const std::string file = write_temp("itplan-cli-template.yaml", text);
  const std::string expected = file +
                               ":39:9: error: templates.dock.participants[0]: template 'dock': participant 0 (truck): "
                               "its start [2.5, 0, 0] is blocked";
  const CommandRun v = itplan("validate " + file);
  EXPECT_EQ(v.status, 2);
  EXPECT_NE(v.err.find(expected), std::string::npos) << v.err;
  const fs::path dir = fresh_temp_dir("itplan-cli-template");
  const CommandRun p = itplan("plan " + file + " --out " + dir.string());
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find(expected), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
}

// A signal that ends the run while it writes: Ctrl-C, kill, a closed
// terminal or ssh session, Ctrl-\\.
class CliSignal : public ::testing::TestWithParam<int> {};

// The run is caught in the middle of writing: stopped (SIGSTOP) as soon as
// inotify tells that its roadmap.graphml.partial was made, which takes some
// 10 ms to fill (a dense roadmap); tried again in the rare run that
// renamed it first. Then the signal, and the run resumed to meet it.
TEST_P(CliSignal, WhileWritingLeavesNoPartialFile) {
  const int signal = GetParam();
  std::string text = slurp(kRiver);
  const auto at = text.find("samples: 400");
  ASSERT_NE(at, std::string::npos);
  const std::string dense = write_temp("river-dense.yaml", text.replace(at, 12, "samples: 6000"));
  bool caught = false;
  for (int attempt = 0; attempt < 10 && !caught; ++attempt) {
    const fs::path dir = fresh_temp_dir("itplan-cli-signal");
    fs::create_directories(dir);
    const fs::path partial = dir / "roadmap.graphml.partial";
    const int watch = inotify_init1(IN_CLOEXEC);
    ASSERT_GE(watch, 0);
    ASSERT_GE(inotify_add_watch(watch, dir.c_str(), IN_CREATE), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const rlimit no_core{0, 0};  // SIGQUIT would dump one
      ::setrlimit(RLIMIT_CORE, &no_core);
      const std::string out = dir.string();
      ::execl(itplan_exe(), "itplan", "plan", dense.c_str(), "--out", out.c_str(), "--graphml", "-q",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Events until the partial appears (at most 120 s: the run plans first).
    bool made = false;
    for (int waited = 0; waited < 1200 && !made; ++waited) {
      pollfd p{watch, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      alignas(inotify_event) char buffer[4096];
      const ssize_t n = ::read(watch, buffer, sizeof buffer);
      for (ssize_t offset = 0; offset < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buffer + offset);
        if (e->len > 0 && std::string(e->name) == partial.filename().string()) made = true;
        offset += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      }
    }
    if (made) ::kill(child, SIGSTOP);
    ::close(watch);
    caught = made && fs::exists(partial);
    ::kill(child, caught ? signal : SIGKILL);
    ::kill(child, SIGCONT);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    if (!caught) continue;
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_FALSE(fs::exists(fs::symlink_status(partial)));
    EXPECT_FALSE(fs::exists(dir / "roadmap.graphml"));
    fs::remove_all(dir);
  }
  EXPECT_TRUE(caught) << "ten runs renamed their partial file before they could be stopped";
}

INSTANTIATE_TEST_SUITE_P(Signals, CliSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT));

}  // namespace
}  // namespace itplan::test
