// A problem in an input file, located as compilers do: FILE:LINE:COLUMN.
#pragma once

#include <itplan/Error.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace itplan::io {

struct Diagnostic {
  scenario::Severity severity = scenario::Severity::error;
  std::string file;
  int line = 1;      // 1-based
  int column = 1;    // 1-based
  std::string path;  // key path, e.g. "robots[2].start"; may be empty
  std::string message;

  // "FILE:LINE:COLUMN: error: PATH: MESSAGE"
  std::string str() const;
};

// Where each key path of a loaded file is, so that problems found after
// loading (a template that cannot be built, say) are reported at their place.
class SourceMap {
 public:
  SourceMap() = default;
  explicit SourceMap(std::string file) : file_(std::move(file)) {}

  // 1-based; `replace` lets a later position win (a name over its value).
  void add(const std::string& path, int line, int column, bool replace = false);
  // The position of the path, or of its nearest recorded ancestor; 1:1 if none.
  std::pair<int, int> position(std::string path) const;
  Diagnostic error(const std::string& path, std::string message) const;

 private:
  std::string file_;
  std::map<std::string, std::pair<int, int>> positions_;
};

// Thrown when an input is rejected; holds every problem found, errors and
// warnings, in file order.
class InputError : public itplan::InputError {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics, std::shared_ptr<const scenario::Scenario> partial = nullptr);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // What could be read of the scenario (values that failed hold defaults),
  // when its shape was right; null otherwise. For drawing what is wrong.
  const std::shared_ptr<const scenario::Scenario>& partial() const { return partial_; }

 private:
  std::vector<Diagnostic> diagnostics_;
  std::shared_ptr<const scenario::Scenario> partial_;
};

}  // namespace itplan::io
