// A small valid scenario as text, and helpers to change one line of it, so a
// test states exactly where the problem it plants is.
#pragma once

#include <itplan/io/ScenarioLoader.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace itplan::test {

inline const char* const kBaseScenario =
    "version: 1\n"                                                             // 1
    "world:\n"                                                                 // 2
    "  bounds: [0, 0, 100, 60]\n"                                              // 3
    "  default_terrain: land\n"                                                // 4
    "  terrain:\n"                                                             // 5
    "    - kind: water\n"                                                      // 6
    "      polygon: [[45, 0], [55, 0], [55, 60], [45, 60]]\n"                  // 7
    "  obstacles:\n"                                                           // 8
    "    - polygon: [[20, 20], [25, 20], [25, 30], [20, 30]]\n"                // 9
    "agent_types:\n"                                                           // 10
    "  truck:\n"                                                               // 11
    "    terrain: [land]\n"                                                    // 12
    "    footprint: {box: [2.0, 1.0]}\n"                                       // 13
    "    speed: 1.5\n"                                                         // 14
    "  boat:\n"                                                                // 15
    "    terrain: [water]\n"                                                   // 16
    "    footprint: {circle: 0.6}\n"                                           // 17
    "    speed: 2.0\n"                                                         // 18
    "robots:\n"                                                                // 19
    "  - {name: truck1, type: truck, start: [10, 30, 0]}\n"                    // 20
    "  - {name: boat1, type: boat, start: [50, 50, 1.5708]}\n"                 // 21
    "templates:\n"                                                             // 22
    "  dock:\n"                                                                // 23
    "    handoff_cost: 4.0\n"                                                  // 24
    "    participants:\n"                                                      // 25
    "      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}\n"           // 26
    "      - {type: boat, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}\n"  // 27
    "placements:\n"                                                            // 28
    "  - {template: dock, pose: [45, 30, 0]}\n"                                // 29
    "tasks:\n"                                                                 // 30
    "  - {name: package, start: [5, 30], goal: [95, 30], radius: 1.0}\n"       // 31
    "planner:\n"                                                               // 32
    "  samples: 400\n";                                                        // 33

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The base scenario with line `n` (1-based) replaced by `line`.
inline std::string with_line(int n, const std::string& line, std::string text = kBaseScenario) {
  auto lines = lines_of(text);
  lines.at(n - 1) = line;
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// The base scenario with `line` inserted before line `n`.
inline std::string insert_line(int n, const std::string& line, std::string text = kBaseScenario) {
  auto lines = lines_of(text);
  lines.insert(lines.begin() + (n - 1), line);
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// 1-based column of the first `token` on line `n` of `text`.
inline int column_of(const std::string& text, int n, const std::string& token, int occurrence = 1) {
  const std::string line = lines_of(text).at(n - 1);
  std::size_t at = std::string::npos, from = 0;
  for (int i = 0; i < occurrence; ++i) {
    at = line.find(token, from);
    from = at + 1;
  }
  EXPECT_NE(at, std::string::npos) << "token '" << token << "' not on line " << n;
  return static_cast<int>(at) + 1;
}

inline std::vector<io::Diagnostic> errors_of(const std::string& text, io::LoadOptions options = {}) {
  try {
    io::load_scenario_text(text, "test.yaml", options);
  } catch (const io::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

// Asserts that loading `text` fails with an error at line:column whose message
// contains `part`.
inline ::testing::AssertionResult rejects_at(const std::string& text, int line, int column, const std::string& part) {
  const auto diagnostics = errors_of(text);
  std::string seen;
  for (const auto& d : diagnostics) {
    seen += "\n  " + d.str();
    if (d.severity == scenario::Severity::error && d.line == line && d.column == column &&
        d.str().find(part) != std::string::npos)
      return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "expected an error at " << line << ":" << column << " containing '" << part
                                       << "', got:" << (seen.empty() ? " nothing" : seen);
}

}  // namespace itplan::test
