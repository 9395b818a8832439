// Path smoothing (search/PathSmoothing.hpp): shorter, never slower, valid,
// ends and kept runs untouched, the same for the same seed (over random
// rivers through the planner: planner/SmoothedPlanPropertyTest.cpp).
#include <itplan/geometry/Motion.hpp>
#include <itplan/search/PathSmoothing.hpp>

#include "support/Worlds.hpp"

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

using geometry::Pose2;

double duration(const geometry::AgentType& t, const std::vector<Pose2>& p) {
  double d = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) d += geometry::motion_duration(t, p[i - 1], p[i]);
  return d;
}

// Zig-zags along y = 10 west of the obstacle at 20..25 x 20..30.
std::vector<Pose2> zigzag() {
  std::vector<Pose2> p;
  for (int i = 0; i <= 10; ++i) p.push_back({5.0 + 3.0 * i, 10.0 + (i % 2 ? 2.5 : -2.5), 0.4 * (i % 3) - 0.4});
  p.front() = {5, 10, 0};
  p.back() = {35, 10, 0};
  return p;
}

TEST(PathSmoothing, AZigZagInTheOpenBecomesOneStraightMotion) {
  const geometry::FreeSpace space(river_world(), truck());
  const auto raw = zigzag();
  search::SmoothingStats stats;
  const auto smooth = search::smooth_path(raw, 1, 1, space, 0.1, 42, stats);
  ASSERT_EQ(smooth.size(), 2u);
  EXPECT_EQ(smooth.front(), raw.front());
  EXPECT_EQ(smooth.back(), raw.back());
  EXPECT_NEAR(duration(truck(), smooth), 30.0 / 1.5, 1e-9);
  EXPECT_GT(stats.checks, 0);
}

TEST(PathSmoothing, KeptRunsStayAndTheRestIsValidAndQuicker) {
  // Round the obstacle: from below it to above it, kept runs of two poses at each end.
  const geometry::FreeSpace space(river_world(), truck());
  std::vector<Pose2> raw{{10, 15, 0},   {12, 15, 0.3},  {18, 17, 1.0}, {17, 24, 1.8},
                         {18, 31, 0.2}, {23, 33, -0.4}, {28, 33, 0.5}, {30, 35, 0}};
  for (std::size_t i = 1; i < raw.size(); ++i) ASSERT_TRUE(space.is_motion_valid(raw[i - 1], raw[i], 0.1)) << i;
  search::SmoothingStats stats;
  const auto smooth = search::smooth_path(raw, 2, 2, space, 0.1, 7, stats);
  ASSERT_GE(smooth.size(), 4u);
  EXPECT_EQ(smooth[0], raw[0]);
  EXPECT_EQ(smooth[1], raw[1]);
  EXPECT_EQ(smooth[smooth.size() - 2], raw[raw.size() - 2]);
  EXPECT_EQ(smooth.back(), raw.back());
  for (std::size_t i = 1; i < smooth.size(); ++i) EXPECT_TRUE(space.is_motion_valid(smooth[i - 1], smooth[i], 0.1));
  EXPECT_LT(duration(truck(), smooth), duration(truck(), raw) - 0.5);
  // Seeded: the same seed, the same path.
  search::SmoothingStats again;
  EXPECT_EQ(search::smooth_path(raw, 2, 2, space, 0.1, 7, again), smooth);
}

TEST(PathSmoothing, ACarsPathFollowsItsCurvesAndIsNoSlower) {
  geometry::AgentType car = truck();
  car.kinematics = {geometry::MotionModel::dubins, 3.0};
  const geometry::FreeSpace space(river_world(), car);
  std::vector<Pose2> raw{{5, 10, 0}, {12, 12, 0.5}, {18, 9, -0.5}, {25, 11, 0.2}, {35, 10, 0}};
  for (std::size_t i = 1; i < raw.size(); ++i) ASSERT_TRUE(space.is_motion_valid(raw[i - 1], raw[i], 0.1)) << i;
  search::SmoothingStats stats;
  const auto smooth = search::smooth_path(raw, 1, 1, space, 0.1, 3, stats);
  for (std::size_t i = 1; i < smooth.size(); ++i) EXPECT_TRUE(space.is_motion_valid(smooth[i - 1], smooth[i], 0.1));
  EXPECT_LE(duration(car, smooth), duration(car, raw) + 1e-9);
  EXPECT_NEAR(duration(car, smooth), 30.0 / 1.5, 1e-9);  // straight ahead, as it starts and ends
}

}  // namespace
}  // namespace itplan::test
