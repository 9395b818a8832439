// The one family of exceptions itplan throws, so that an embedding program
// catches one type (README, "Errors"). Outcomes of planning are values
// (planner::Status), never these.
//
//   itplan::Error
//   ├── itplan::InputError          bad input: a scenario, a task, a file
//   │   ├── io::InputError          ... located in a file (line, column)
//   │   ├── maps::MapImportError      ... a map import-map cannot use
//   │   └── scenario::InvalidScenario  ... located by key path
//   ├── maps::MapImportStopped        an import ended by its time limit or a cancel
//   ├── templates::TemplateError    a template that cannot be built
//   ├── placement::PlacementError   an automatic placement that fits nowhere
//   ├── itplan::UsageError          a call the API's contract forbids
//   └── itplan::OutputError         a file or picture that cannot be written
#pragma once

#include <stdexcept>
#include <string>

namespace itplan {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The input says something itplan cannot accept.
class InputError : public Error {
 public:
  using Error::Error;
};

// Misuse: calls out of order, arguments a documented precondition excludes.
class UsageError : public Error {
 public:
  using Error::Error;
};

// A result that cannot be written out (a file, a picture too large to draw).
class OutputError : public Error {
 public:
  using Error::Error;
};

}  // namespace itplan
