// What goes wrong while a fleet executes its schedule (docs/formats.md
// section 11): stops while driving, robots that break down, hand-off
// places that close.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <optional>
#include <string>
#include <vector>

namespace itplan::execution {

// While a robot drives, stops come as a Poisson process of `rate` per
// second of driving; each holds it for a time uniform in [min, max] seconds.
struct Delays {
  double rate = 0.0;
  double min = 0.0, max = 0.0;
};

// The robot stops where it is at `time`, for `duration` seconds (for good when none).
struct Breakdown {
  int robot = -1;
  double time = 0.0;
  std::optional<double> duration;
};

// No hand-off may begin at the placement from `from` until `until`.
struct Closure {
  int placement = -1;
  double from = 0.0, until = 0.0;
};

struct Faults {
  std::optional<Delays> delays;
  std::vector<Breakdown> breakdowns;
  std::vector<Closure> closures;
  bool none() const { return !delays && breakdowns.empty() && closures.empty(); }
};

enum class FaultKind { delay, breakdown, closure };
const char* to_string(FaultKind kind);

// One fault as it happened (faults.csv), or as an online session was told it
// (PlanResult::faults).
struct FaultRecord {
  int robot = -1;  // none for closures
  FaultKind kind = FaultKind::delay;
  double start = 0.0, end = 0.0;  // end infinite: for good
  geometry::Pose2 where;          // the robot's pose
  int placement = -1;             // closures
};

// Faults in faults.csv's order: by start, then robot (stable otherwise).
void sort_faults(std::vector<FaultRecord>& faults);

// Parsers of the command line's forms, throwing itplan::UsageError that
// says what was expected: "RATE:MIN:MAX", "ROBOT@T[:DURATION]" (the robot's
// name), "PLACEMENT@T1:T2" (its index).
Delays parse_delays(const std::string& text);
Breakdown parse_breakdown(const std::string& text, const std::vector<std::string>& robots);
Closure parse_closure(const std::string& text, int placements);

}  // namespace itplan::execution
