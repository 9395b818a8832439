#include <itplan/geometry/Motion.hpp>

#include <itplan/core/Numbers.hpp>
#include "support/Worlds.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace itplan::test {
namespace {

using core::kPi;
using geometry::Pose2;

TEST(Motion, DurationIsTheSlowerOfDrivingAndTurning) {
  const auto t = truck();  // 1.5 m/s, 1 rad/s
  EXPECT_DOUBLE_EQ(geometry::motion_duration(t, {0, 0, 0}, {3, 4, 0}), 5.0 / 1.5);
  EXPECT_DOUBLE_EQ(geometry::motion_duration(t, {0, 0, 0}, {0.3, 0, 2.0}), 2.0);
  // The heading turns the short way: from 3 to -3 is 2*pi - 6, not 6.
  EXPECT_NEAR(geometry::motion_duration(t, {0, 0, 3.0}, {0, 0, -3.0}), 2 * kPi - 6.0, 1e-12);
}

TEST(Motion, InterpolationTurnsTheShortWay) {
  const Pose2 mid = geometry::interpolate({0, 0, 3.0}, {2, 4, -3.0}, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, 2.0);
  EXPECT_NEAR(std::abs(mid.theta), kPi, 1e-12);
}

TEST(Motion, StepsBoundTheTravelOfEveryFootprintPoint) {
  EXPECT_EQ(geometry::motion_steps({0, 0, 0}, {1, 0, 0}, 1.0, 0.1), 10);
  EXPECT_EQ(geometry::motion_steps({0, 0, 0}, {0, 0, 1.0}, 2.0, 0.1), 20);  // a 2 m radius sweeps 2 m
  EXPECT_EQ(geometry::motion_steps({0, 0, 0}, {0, 0, 0}, 1.0, 0.1), 1);
}

TEST(Motion, ValidityChecksEveryStep) {
  const geometry::FreeSpace f(river_world(), truck());
  EXPECT_TRUE(f.is_motion_valid({10, 10, 0}, {40, 10, 0}, 0.1));
  EXPECT_FALSE(f.is_motion_valid({15, 25, 0}, {30, 25, 0}, 0.1));  // through the obstacle
  EXPECT_FALSE(f.is_motion_valid({40, 10, 0}, {60, 10, 0}, 0.1));  // across the river
}

TEST(Motion, TurningInPlaceSweepsTheCorners) {
  const geometry::FreeSpace f(river_world(), truck());
  // Both ends are valid, but at 45 degrees the corner reaches into the water.
  ASSERT_TRUE(f.is_valid({44, 30, kPi / 2}));
  ASSERT_TRUE(f.is_valid({44, 30, 0}));
  EXPECT_FALSE(f.is_motion_valid({44, 30, kPi / 2}, {44, 30, 0}, 0.1));
  EXPECT_TRUE(f.is_motion_valid({43, 30, kPi / 2}, {43, 30, 0}, 0.1));
}

}  // namespace
}  // namespace itplan::test
