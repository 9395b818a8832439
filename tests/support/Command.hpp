// Runs the itplan command as a user would, capturing its output and exit status.
#pragma once

#include "support/Paths.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace itplan::test {

namespace fs = std::filesystem;

struct CommandRun {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// This test process's own scratch folder, removed when the process ends. CTest
// runs test processes side by side and each one's set-up (parameter lists
// included) writes its files afresh: a shared name in /tmp would be rewritten
// while another process reads it.
inline const fs::path& temp_dir() {
  struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("itplan-test-" + std::to_string(::getpid()));
    Scratch() { fs::create_directories(dir); }
    ~Scratch() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

inline fs::path temp_path(const std::string& name) { return temp_dir() / name; }

// A shell command line's exit status, standard output and standard error.
inline CommandRun run_command(const std::string& command) {
  const fs::path dir = temp_path("command-output");
  fs::create_directories(dir);
  const std::string cmd = command + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int raw = std::system(cmd.c_str());
  CommandRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  fs::remove_all(dir);
  return r;
}

inline CommandRun itplan(const std::string& args) { return run_command(std::string(itplan_exe()) + " " + args); }

// A folder in the scratch folder, removed if it was there (not made).
inline fs::path fresh_temp_dir(const std::string& name) {
  const fs::path dir = temp_path(name);
  fs::remove_all(dir);
  return dir;
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = temp_path(name);
  std::ofstream(p) << text;
  return p.string();
}

inline const std::string kExamples = std::string(source_dir()) + "/examples/";
inline const std::string kRiver = kExamples + "river.yaml";

}  // namespace itplan::test
