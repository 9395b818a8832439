// Our Dubins and Reeds-Shepp curves against OMPL's (built where OMPL is
// installed): the same shortest length for every pose pair of a fixed
// random sample, near and far, with turning radii from tight to wide.
#include <itplan/core/Rng.hpp>
#include <itplan/geometry/Curves.hpp>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <random>

namespace itplan::test {
namespace {

using geometry::Pose2;

template <class Space>
double ompl_length(const std::shared_ptr<Space>& space, const Pose2& a, const Pose2& b) {
  ompl::base::ScopedState<ompl::base::SE2StateSpace> s(space), t(space);
  s->setXY(a.x, a.y);
  s->setYaw(a.theta);
  t->setXY(b.x, b.y);
  t->setYaw(b.theta);
  return space->distance(s.get(), t.get());
}

TEST(CurvesAgainstOmpl, SameShortestLengths) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int dubins_checked = 0, rs_checked = 0;
  for (const double radius : {0.5, 2.0, 6.0, 15.0}) {
    const auto dubins = std::make_shared<ompl::base::DubinsStateSpace>(radius);
    const auto rs = std::make_shared<ompl::base::ReedsSheppStateSpace>(radius);
    for (int i = 0; i < 2000; ++i) {
      // Half the pairs within two radii: where the three- to five-piece words win.
      const double spread = i % 2 ? 4.0 * radius : 60.0;
      const auto coord = [&] { return (unit(rng) - 0.5) * spread; };
      const auto heading = [&] { return (unit(rng) * 2.0 - 1.0) * std::numbers::pi; };
      const Pose2 a{coord(), coord(), heading()}, b{coord(), coord(), heading()};
      const double ours_d = geometry::dubins_curve(a, b, radius).length();
      const double theirs_d = ompl_length(dubins, a, b);
      EXPECT_NEAR(ours_d, theirs_d, 1e-6 * (1.0 + theirs_d))
          << "dubins r=" << radius << " from " << geometry::to_string(a) << " to " << geometry::to_string(b);
      const double ours_rs = geometry::reeds_shepp_curve(a, b, radius).length();
      const double theirs_rs = ompl_length(rs, a, b);
      EXPECT_NEAR(ours_rs, theirs_rs, 1e-6 * (1.0 + theirs_rs))
          << "reeds_shepp r=" << radius << " from " << geometry::to_string(a) << " to " << geometry::to_string(b);
      ++dubins_checked, ++rs_checked;
    }
  }
  EXPECT_EQ(dubins_checked, 8000);
  EXPECT_EQ(rs_checked, 8000);
}

}  // namespace
}  // namespace itplan::test
