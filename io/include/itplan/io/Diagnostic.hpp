// A problem in an input file, located as compilers do: FILE:LINE:COLUMN.
#pragma once

#include <itplan/search/ScenarioCheck.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace itplan::io {

struct Diagnostic {
  search::Severity severity = search::Severity::error;
  std::string file;
  int line = 1;    // 1-based
  int column = 1;  // 1-based
  std::string path;     // key path, e.g. "robots[2].start"; may be empty
  std::string message;

  // "FILE:LINE:COLUMN: error: PATH: MESSAGE"
  std::string str() const;
};

// Thrown when an input is rejected; holds every problem found, errors and
// warnings, in file order.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace itplan::io
