#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Pose2.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

using core::kPi;
using geometry::Pose2;

rc::Gen<Pose2> arbitrary_pose() {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(-100000, 100000), rc::gen::inRange(-100000, 100000),
                                     rc::gen::inRange(-31416, 31416)),
                      [](const std::tuple<int, int, int>& t) {
                        return Pose2{std::get<0>(t) / 1000.0, std::get<1>(t) / 1000.0, std::get<2>(t) / 10000.0};
                      });
}

bool near(const Pose2& a, const Pose2& b, double eps = 1e-9) {
  return std::abs(a.x - b.x) < eps && std::abs(a.y - b.y) < eps &&
         std::abs(geometry::angle_difference(a.theta, b.theta)) < eps;
}

TEST(Pose2, ComposeRotatesTheSecondPoseByTheFirst) {
  // Not a multiple of a right angle: a swapped sine would show here.
  const Pose2 placement{45, 30, kPi / 6};
  const Pose2 local{-1.8, 0.5, 0.2};
  const Pose2 world = geometry::compose(placement, local);
  EXPECT_NEAR(world.x, 45 + std::cos(kPi / 6) * -1.8 - std::sin(kPi / 6) * 0.5, 1e-12);
  EXPECT_NEAR(world.y, 30 + std::sin(kPi / 6) * -1.8 + std::cos(kPi / 6) * 0.5, 1e-12);
  EXPECT_NEAR(world.theta, kPi / 6 + 0.2, 1e-12);
}

TEST(Pose2, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(geometry::wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(geometry::wrap_angle(-kPi), kPi);
  EXPECT_NEAR(geometry::wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(geometry::angle_difference(3.0, -3.0), 2 * kPi - 6.0, 1e-12);  // the short way, across pi
}

TEST(Pose2, IsometryAgreesWithTransform) {
  const Pose2 p{1.5, -2.0, 0.7};
  const geometry::Point2 local(0.3, 4.0);
  EXPECT_TRUE((p.isometry() * local).isApprox(p.transform(local)));
}

RC_GTEST_PROP(Pose2Properties, ComposeWithInverseIsIdentity, ()) {
  const Pose2 p = *arbitrary_pose();
  RC_ASSERT(near(geometry::compose(p, geometry::inverse(p)), Pose2{}, 1e-7));
  RC_ASSERT(near(geometry::compose(geometry::inverse(p), p), Pose2{}, 1e-7));
}

RC_GTEST_PROP(Pose2Properties, CompositionIsAssociative, ()) {
  const Pose2 a = *arbitrary_pose(), b = *arbitrary_pose(), c = *arbitrary_pose();
  RC_ASSERT(near(geometry::compose(geometry::compose(a, b), c), geometry::compose(a, geometry::compose(b, c)), 1e-6));
}

RC_GTEST_PROP(Pose2Properties, InverseOfCompositionReversesOrder, ()) {
  const Pose2 a = *arbitrary_pose(), b = *arbitrary_pose();
  RC_ASSERT(near(geometry::inverse(geometry::compose(a, b)),
                 geometry::compose(geometry::inverse(b), geometry::inverse(a)), 1e-6));
}

// The fast paths of wrap_angle and angle_difference give exactly what
// std::remainder gives, bit for bit, so plans do not depend on which ran.
RC_GTEST_PROP(Pose2Properties, AngleArithmeticEqualsRemainderExactly, ()) {
  const double a = *rc::gen::inRange(-200000000, 200000000) / 1e7;
  const double b = *rc::gen::inRange(-200000000, 200000000) / 1e7;
  double wrapped = std::remainder(a, 2 * kPi);
  if (wrapped <= -kPi) wrapped += 2 * kPi;
  RC_ASSERT(geometry::wrap_angle(a) == wrapped);
  RC_ASSERT(geometry::angle_difference(a, b) == std::remainder(b - a, 2 * kPi));
  for (const double edge : {kPi, -kPi, 3 * kPi, -3 * kPi, 2 * kPi}) {
    double w = std::remainder(edge, 2 * kPi);
    if (w <= -kPi) w += 2 * kPi;
    RC_ASSERT(geometry::wrap_angle(edge) == w);
    RC_ASSERT(geometry::angle_difference(0.0, edge) == std::remainder(edge, 2 * kPi));
  }
}

}  // namespace
}  // namespace itplan::test
