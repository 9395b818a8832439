// The stop condition every long operation takes (README, "Stopping"): a
// wall-clock deadline and a flag another thread may raise, checked where
// work is cut into small steps. An operation that must stop
// throws Stopped, which the planner and placement turn into a status
// (timeout or cancelled); Stopped never leaves the library.
// Not in the paper: time limits and cancellation for every planning call.
#pragma once

#include <itplan/Error.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>

namespace itplan::core {

// Why a long operation stopped early.
enum class StopReason { none, time_limit, cancelled };

struct Stopped : Error {
  explicit Stopped(StopReason why)
      : Error(why == StopReason::cancelled ? "cancelled" : "the time limit ran out"), reason(why) {}
  StopReason reason;
};

// A flag a caller raises, from any thread, to stop the calls it was given to.
// Copies share one flag.
class CancelToken {
 public:
  CancelToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { flag_->store(true, std::memory_order_relaxed); }
  bool cancelled() const { return flag_->load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  // Never stops.
  StopCondition() = default;
  // A limit this long or longer (about 32 years) never stops: the clock's
  // nanoseconds would overflow near 9.2e9 s.
  static constexpr double kNoLimit = 1e9;

  // Stops `seconds` from now; a limit of 0 or less (or NaN) stops at once,
  // one of kNoLimit or more never.
  static StopCondition after(double seconds) {
    StopCondition s;
    if (seconds >= kNoLimit) return s;
    s.limited_ = true;
    const double bounded = seconds > 0 ? seconds : 0.0;
    s.deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(bounded));
    return s;
  }
  // The same, stopping `seconds` from now at the latest (no change for 0 or less).
  StopCondition within(double seconds) const {
    if (!(seconds > 0) || seconds >= kNoLimit) return *this;
    StopCondition s = *this;
    const StopCondition limit = after(seconds);
    if (!s.limited_ || limit.deadline_ < s.deadline_) s.limited_ = true, s.deadline_ = limit.deadline_;
    return s;
  }
  // Also stops once `token` is cancelled.
  StopCondition& cancelled_by(CancelToken token) {
    token_ = std::move(token);
    return *this;
  }

  StopReason reason() const {
    if (token_ && token_->cancelled()) return StopReason::cancelled;
    if (limited_ && Clock::now() >= deadline_) return StopReason::time_limit;
    return StopReason::none;
  }
  bool expired() const { return reason() != StopReason::none; }
  void check() const {
    if (const StopReason why = reason(); why != StopReason::none) throw Stopped(why);
  }

 private:
  bool limited_ = false;
  Clock::time_point deadline_{};
  std::optional<CancelToken> token_;
};

}  // namespace itplan::core
