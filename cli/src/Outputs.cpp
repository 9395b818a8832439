#include "Outputs.hpp"

#include "ExitStatus.hpp"

#include <itplan/Error.hpp>
#include <itplan/io/OutputFile.hpp>

#include <unistd.h>
#include <algorithm>
#include <csignal>
#include <cstring>
#include <iostream>
#include <iterator>

namespace itplan::cli {
namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// The nearest ancestor that exists, and why it cannot hold new entries.
std::optional<std::string> ancestor_problem(const fs::path& target) {
  std::error_code ec;
  fs::path at = target.parent_path();
  while (!at.empty() && !fs::exists(at, ec)) at = at.parent_path();
  if (at.empty()) at = ".";
  if (!fs::is_directory(at, ec)) return quoted(target) + " cannot be made: " + quoted(at) + " is a file, not a folder";
  if (::access(at.c_str(), W_OK | X_OK) != 0)
    return quoted(target) + " cannot be made: no permission to write in " + quoted(at);
  return std::nullopt;
}

// Paths of the .partial files to remove on a signal, as plain C strings:
// the handler may only call async-signal-safe functions (unlink, raise).
constexpr std::size_t kMaxPartials = 16;
constexpr std::size_t kMaxPathBytes = 4096;
char g_partials[kMaxPartials][kMaxPathBytes];
volatile std::sig_atomic_t g_partial_count = 0;

extern "C" void remove_partials_and_reraise(int signal) {
  for (std::sig_atomic_t i = 0; i < g_partial_count; ++i) ::unlink(g_partials[i]);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

std::optional<std::string> folder_problem(const fs::path& dir) {
  if (dir.empty()) return std::string("expected a folder, found an empty path");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return quoted(dir) + " is a file, not a folder";
    if (::access(dir.c_str(), W_OK | X_OK) != 0) return "no permission to write in " + quoted(dir);
    return std::nullopt;
  }
  return ancestor_problem(dir);
}

std::optional<std::string> file_problem(const fs::path& file, std::initializer_list<std::string_view> extensions) {
  if (file.empty()) return std::string("expected a file name, found an empty path");
  const std::string extension = file.extension().string();
  if (extensions.size() > 0 &&
      std::none_of(extensions.begin(), extensions.end(), [&](std::string_view e) { return e == extension; })) {
    std::string list;
    const std::size_t n = extensions.size();
    for (std::size_t i = 0; i < n; ++i)
      list += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(extensions.begin()[i]);
    return "expected a file ending in " + list + ", found " + quoted(file);
  }
  std::error_code ec;
  if (fs::is_directory(file, ec)) return quoted(file) + " is a folder, expected a file";
  try {
    io::output_place(file);  // a block device, a link to nothing
  } catch (const OutputError& e) {
    return e.what();
  }
  if (fs::exists(file, ec)) return std::nullopt;
  return ancestor_problem(file);
}

int refuse_output(std::string_view option, const std::string& problem) {
  std::cerr << "itplan: " << option << ": " << problem << '\n';
  return kBadInput;
}

const std::vector<std::string>& plan_output_names() {
  static const std::vector<std::string> names{"plan.json", "roadmap.graphml", "roadmap.graphml.gz", "plan.svg",
                                              "plan.png",  "timeline.svg",    "timeline.png",       "plan.html"};
  return names;
}

std::optional<std::string> remove_outputs(const fs::path& dir, const std::vector<std::string>& names) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  for (const auto& name : names) {
    // A folder where an output goes would stop the run at its end: say so now.
    if (fs::is_directory(fs::symlink_status(dir / name, ec)))
      return quoted(dir / name) + " is a folder, where the run writes a file";
    for (const fs::path& p : {dir / name, dir / (name + ".partial")}) {
      // Only regular files: a run never makes anything else under these names.
      if (!fs::is_regular_file(fs::symlink_status(p, ec))) continue;
      if (!fs::remove(p, ec) && ec) return "cannot remove " + quoted(p) + " of an earlier run: " + ec.message();
    }
  }
  return std::nullopt;
}

void remove_partials_on_signal(const std::vector<fs::path>& files) {
  // Ignored while the table changes; a signal the process was started
  // ignoring (a background job's SIGINT) stays ignored.
  // SIGHUP: the terminal or ssh session closed; SIGQUIT: Ctrl-\.
  constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
  decltype(SIG_IGN) was[std::size(kSignals)];
  for (std::size_t i = 0; i < std::size(kSignals); ++i) was[i] = std::signal(kSignals[i], SIG_IGN);
  std::sig_atomic_t count = 0;
  for (const auto& f : files) {
    const std::string partial = f.string() + ".partial";
    if (count == static_cast<std::sig_atomic_t>(kMaxPartials) || partial.size() >= kMaxPathBytes) continue;
    std::memcpy(g_partials[count], partial.c_str(), partial.size() + 1);
    ++count;
  }
  g_partial_count = count;
  for (std::size_t i = 0; i < std::size(kSignals); ++i)
    if (was[i] != SIG_IGN) std::signal(kSignals[i], remove_partials_and_reraise);
}

}  // namespace itplan::cli
