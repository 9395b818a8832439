// Dubins and Reeds-Shepp curves: known cases, and properties over random
// pose pairs (rapidcheck): the curve ends exactly at the goal, is never
// shorter than the straight line, is symmetric where the model is, and its
// samples are what outside checkers may rely on.
#include <itplan/geometry/Curves.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/Motion.hpp>

#include <itplan/core/Numbers.hpp>
#include "support/Worlds.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

using core::kPi;
using geometry::Curve;
using geometry::Pose2;
using geometry::Steer;

rc::Gen<double> in_range(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1000001), [=](int i) { return lo + (hi - lo) * i / 1000000.0; });
}
rc::Gen<Pose2> any_pose() {
  return rc::gen::map(rc::gen::tuple(in_range(-30, 30), in_range(-30, 30), in_range(-kPi, kPi)), [](const auto& t) {
    return Pose2{std::get<0>(t), std::get<1>(t), std::get<2>(t)};
  });
}

// A pose facing the other way: a forward curve driven backwards in time.
Pose2 flipped(const Pose2& p) { return {p.x, p.y, geometry::wrap_angle(p.theta + kPi)}; }

void expect_ends_at(const Curve& c, const Pose2& to) {
  const Pose2 end = c.end();
  EXPECT_NEAR(end.x, to.x, 1e-6);
  EXPECT_NEAR(end.y, to.y, 1e-6);
  EXPECT_NEAR(geometry::angle_difference(end.theta, to.theta), 0.0, 1e-7);
}

geometry::AgentType car(geometry::MotionModel model, double radius) {
  geometry::AgentType t = truck();
  t.kinematics = {model, radius};
  return t;
}

TEST(Curves, StraightAheadIsOneLine) {
  const Curve c = geometry::dubins_curve({0, 0, 0}, {10, 0, 0}, 2.0);
  ASSERT_EQ(c.size(), 1);
  EXPECT_EQ(c.piece(0).steer, Steer::straight);
  EXPECT_NEAR(c.length(), 10.0, 1e-12);
}

TEST(Curves, AUTurnIsHalfACircle) {
  const Curve c = geometry::dubins_curve({0, 0, 0}, {0, 6, kPi}, 3.0);
  EXPECT_NEAR(c.length(), 3.0 * kPi, 1e-9);
  ASSERT_EQ(c.size(), 1);
  EXPECT_EQ(c.piece(0).steer, Steer::left);
  expect_ends_at(c, {0, 6, kPi});
}

TEST(Curves, ReedsSheppBacksUpWhereDubinsGoesRound) {
  // Straight behind: Reeds-Shepp reverses 5 m; Dubins must turn round twice.
  const Curve rs = geometry::reeds_shepp_curve({0, 0, 0}, {-5, 0, 0}, 2.0);
  EXPECT_NEAR(rs.length(), 5.0, 1e-9);
  ASSERT_EQ(rs.size(), 1);
  EXPECT_LT(rs.piece(0).length, 0.0);
  const Curve d = geometry::dubins_curve({0, 0, 0}, {-5, 0, 0}, 2.0);
  EXPECT_GT(d.length(), 5.0 + 2.0 * kPi);
  for (int i = 0; i < d.size(); ++i) EXPECT_GE(d.piece(i).length, 0.0);
}

TEST(Curves, DurationSlowsOnArcsWhereTheTurnRateLimits) {
  // 1.5 m/s on a 1 m radius turns at 1.5 rad/s, more than the truck's 1 rad/s.
  const auto fast = car(geometry::MotionModel::dubins, 1.0);
  EXPECT_NEAR(geometry::motion_duration(fast, {0, 0, 0}, {0, 2, kPi}), kPi / 1.0, 1e-9);
  const auto wide = car(geometry::MotionModel::dubins, 3.0);
  EXPECT_NEAR(geometry::motion_duration(wide, {0, 0, 0}, {0, 6, kPi}), 3.0 * kPi / 1.5, 1e-9);
}

RC_GTEST_PROP(CurveProperties, EndAtTheGoalAndAreNoShorterThanTheLine, ()) {
  const Pose2 a = *any_pose(), b = *any_pose();
  const double r = *in_range(0.5, 10.0);
  const double line = std::hypot(b.x - a.x, b.y - a.y);
  for (const Curve& c : {geometry::dubins_curve(a, b, r), geometry::reeds_shepp_curve(a, b, r)}) {
    const Pose2 end = c.end();
    RC_ASSERT(std::abs(end.x - b.x) < 1e-6 && std::abs(end.y - b.y) < 1e-6);
    RC_ASSERT(std::abs(geometry::angle_difference(end.theta, b.theta)) < 1e-7);
    RC_ASSERT(c.length() >= line - 1e-9);
    RC_ASSERT(c.size() >= 1 || (line < 1e-12 && std::abs(geometry::angle_difference(a.theta, b.theta)) < 1e-12));
  }
}

RC_GTEST_PROP(CurveProperties, SymmetricWhereTheModelIs, ()) {
  const Pose2 a = *any_pose(), b = *any_pose();
  const double r = *in_range(0.5, 10.0);
  const double rs = geometry::reeds_shepp_curve(a, b, r).length();
  // Reeds-Shepp: any curve driven backwards is one; so b to a is as long.
  RC_ASSERT(std::abs(rs - geometry::reeds_shepp_curve(b, a, r).length()) < 1e-7 * (1.0 + rs));
  // Dubins: a to b forward is b to a with both headings flipped, driven backwards.
  const double d = geometry::dubins_curve(a, b, r).length();
  RC_ASSERT(std::abs(d - geometry::dubins_curve(flipped(b), flipped(a), r).length()) < 1e-7 * (1.0 + d));
  // Reversing may only help; and a curve scales with its radius.
  RC_ASSERT(rs <= d + 1e-9);
  const Pose2 a2{2 * a.x, 2 * a.y, a.theta}, b2{2 * b.x, 2 * b.y, b.theta};
  RC_ASSERT(std::abs(geometry::dubins_curve(a2, b2, 2 * r).length() - 2 * d) < 1e-6 * (1.0 + d));
}

RC_GTEST_PROP(CurveProperties, SamplesStepAlongTheHeadingNoTighterThanTheRadius, ()) {
  const Pose2 a = *any_pose(), b = *any_pose();
  const double r = *in_range(0.5, 10.0);
  const bool reverse = *rc::gen::arbitrary<bool>();
  const auto type = car(reverse ? geometry::MotionModel::reeds_shepp : geometry::MotionModel::dubins, r);
  const double resolution = 0.25;
  const auto samples = geometry::motion_samples(type, a, b, resolution);
  RC_ASSERT(samples.front().pose == a);
  RC_ASSERT(samples.back().pose == b);
  RC_ASSERT(std::abs(samples.back().t - geometry::motion_duration(type, a, b)) < 1e-9 * (1.0 + samples.back().t));
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const Pose2 &p = samples[i - 1].pose, &q = samples[i].pose;
    const double chord = std::hypot(q.x - p.x, q.y - p.y);
    const double turn = geometry::angle_difference(p.theta, q.theta);
    RC_ASSERT(samples[i].t >= samples[i - 1].t);
    RC_ASSERT(chord <= resolution + 1e-9);
    if (chord < 1e-9) continue;
    // Along the mean heading (forward, or backward for Reeds-Shepp), and a
    // chord of an arc no tighter than the radius.
    const double mean = p.theta + 0.5 * turn;
    const double along = ((q.x - p.x) * std::cos(mean) + (q.y - p.y) * std::sin(mean)) / chord;
    RC_ASSERT((reverse ? std::abs(along) : along) > 1.0 - 1e-6);
    RC_ASSERT(chord >= 2.0 * r * std::abs(std::sin(0.5 * turn)) * (1.0 - 1e-6));
  }
}

TEST(Curves, ACarCannotTurnRoundInACorridorWhereAHolonomicRobotCan) {
  // Land everywhere, obstacles leaving a corridor 2.4 m wide along y = 20.
  geometry::World w;
  w.bounds = {0, 0, 60, 40};
  w.default_terrain = "land";
  w.obstacles.push_back({{{0, 0}, {60, 0}, {60, 18.8}, {0, 18.8}}});
  w.obstacles.push_back({{{0, 21.2}, {60, 21.2}, {60, 40}, {0, 40}}});
  geometry::AgentType small = truck();
  small.footprint = geometry::BoxFootprint{1.0, 0.6};
  const Pose2 a{30, 20, 0}, b{30, 20, kPi}, ahead{40, 20, 0};
  EXPECT_TRUE(geometry::FreeSpace(w, small).is_motion_valid(a, b, 0.05));
  for (const auto model : {geometry::MotionModel::dubins, geometry::MotionModel::reeds_shepp}) {
    geometry::AgentType c = small;
    c.kinematics = {model, 3.0};
    const geometry::FreeSpace f(w, c);
    EXPECT_FALSE(f.is_motion_valid(a, b, 0.05)) << geometry::to_string(model);
    EXPECT_TRUE(f.is_motion_valid(a, ahead, 0.05)) << geometry::to_string(model);
  }
  // Backing along the corridor is a Reeds-Shepp motion only.
  geometry::AgentType d = small, rs = small;
  d.kinematics = {geometry::MotionModel::dubins, 3.0};
  rs.kinematics = {geometry::MotionModel::reeds_shepp, 3.0};
  EXPECT_FALSE(geometry::FreeSpace(w, d).is_motion_valid(ahead, a, 0.05));
  EXPECT_TRUE(geometry::FreeSpace(w, rs).is_motion_valid(ahead, a, 0.05));
}

}  // namespace
}  // namespace itplan::test
