// The stop condition long operations take (DESIGN.md: "Long operations take a
// stop condition"): a wall-clock deadline, checked where work is cut into
// small steps. An operation that runs out throws TimeLimitReached, which the
// planner turns into a `timeout` status.
// Not in the paper: time limits for every planning call.
#pragma once

#include <chrono>
#include <stdexcept>

namespace itplan::geometry {

struct TimeLimitReached : std::runtime_error {
  TimeLimitReached() : std::runtime_error("the time limit ran out") {}
};

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  // Never stops.
  StopCondition() = default;
  // Stops `seconds` from now; a limit of 0 or less stops at once.
  static StopCondition after(double seconds) {
    StopCondition s;
    s.limited_ = true;
    s.deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    return s;
  }

  bool expired() const { return limited_ && Clock::now() >= deadline_; }
  void check() const {
    if (expired()) throw TimeLimitReached();
  }

 private:
  bool limited_ = false;
  Clock::time_point deadline_{};
};

}  // namespace itplan::geometry
