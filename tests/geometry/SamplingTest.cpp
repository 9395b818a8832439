#include "support/Worlds.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>

namespace itplan::test {
namespace {

using core::Rng;
using geometry::FreeSpace;

TEST(Sampling, SameSeedSamePoses) {
  const FreeSpace f(river_world(), truck());
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) {
    const auto pa = f.sample_valid_pose(a), pb = f.sample_valid_pose(b);
    ASSERT_TRUE(pa && pb);
    EXPECT_EQ(*pa, *pb);
  }
}

TEST(Sampling, SampledPosesAreValidAndCoverTheFreeSpace) {
  const FreeSpace f(river_world(), truck());
  Rng rng(3);
  int left = 0, right = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto p = f.sample_valid_pose(rng);
    ASSERT_TRUE(p);
    ASSERT_TRUE(f.is_valid(*p));
    (p->x < 45 ? left : right)++;
  }
  // Both banks have the same area less the obstacles (2250 - 50 vs 2250 - 48 m^2).
  EXPECT_NEAR(left / 2000.0, 0.5, 0.05);
}

TEST(Sampling, StaysEfficientWhenFreeSpaceIsATinyPartOfTheBounds) {
  geometry::World w;
  w.bounds = {0, 0, 1000, 1000};
  w.default_terrain = "land";
  w.terrain.push_back({"pond", {{500, 500}, {502, 500}, {502, 502}, {500, 502}}, {}});  // 4 m^2 of 10^6
  const geometry::AgentType duck{"duck", {"pond"}, geometry::CircleFootprint{0.2}, 1, 1};
  const FreeSpace f(w, duck);
  Rng rng(5);
  for (int i = 0; i < 1000; ++i) {
    const auto p = f.sample_point(rng);
    ASSERT_TRUE(p);
    ASSERT_TRUE(p->x() >= 500 && p->x() <= 502 && p->y() >= 500 && p->y() <= 502);
  }
  // Only the 0.2 m margin is rejected: 10 attempts are plenty (rejection from the bounds would need ~400,000).
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(f.sample_valid_pose(rng, 10));
}

RC_GTEST_PROP(SamplingProperties, EverySampledPoseIsValid, (std::uint64_t seed)) {
  const FreeSpace f(river_world(), boat());
  Rng rng(seed);
  const auto p = f.sample_valid_pose(rng);
  RC_ASSERT(p.has_value());
  RC_ASSERT(f.is_valid(*p));
}

}  // namespace
}  // namespace itplan::test
