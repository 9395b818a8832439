#include <itplan/core/StopCondition.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

namespace itplan::test {
namespace {

using core::CancelToken;
using core::StopCondition;
using core::StopReason;

TEST(StopCondition, TheDefaultAndLimitsFromKNoLimitOnNeverStop) {
  EXPECT_EQ(StopCondition().reason(), StopReason::none);
  EXPECT_EQ(StopCondition::after(StopCondition::kNoLimit).reason(), StopReason::none);
  EXPECT_EQ(StopCondition::after(std::numeric_limits<double>::infinity()).reason(), StopReason::none);
  EXPECT_NO_THROW(StopCondition::after(1e12).check());
}

TEST(StopCondition, ZeroNegativeAndNaNStopAtOnce) {
  for (const double s : {0.0, -1.0, std::nan("")}) {
    const StopCondition stop = StopCondition::after(s);
    EXPECT_EQ(stop.reason(), StopReason::time_limit) << s;
    EXPECT_THROW(stop.check(), core::Stopped) << s;
  }
}

TEST(StopCondition, WithinKeepsTheEarlierDeadline) {
  EXPECT_EQ(StopCondition::after(0).within(3600).reason(), StopReason::time_limit);
  EXPECT_EQ(StopCondition::after(3600).within(0).reason(), StopReason::none);  // 0: no change
  EXPECT_EQ(StopCondition().within(3600).reason(), StopReason::none);
  const StopCondition soon = StopCondition().within(0.001);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(soon.reason(), StopReason::time_limit);
}

TEST(StopCondition, ATokenCancelsEveryCopyAndCancellingOutranksTheClock) {
  const CancelToken token;
  StopCondition stop = StopCondition::after(0);
  stop.cancelled_by(token);
  const StopCondition copy = stop;
  EXPECT_EQ(copy.reason(), StopReason::time_limit);
  std::thread([token] { token.cancel(); }).join();
  EXPECT_EQ(stop.reason(), StopReason::cancelled);
  EXPECT_EQ(copy.reason(), StopReason::cancelled);
  try {
    copy.check();
    FAIL() << "no throw";
  } catch (const core::Stopped& e) {
    EXPECT_EQ(e.reason, StopReason::cancelled);
    EXPECT_STREQ(e.what(), "cancelled");
  }
}

}  // namespace
}  // namespace itplan::test
