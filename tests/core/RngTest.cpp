#include <itplan/core/Rng.hpp>

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace itplan::test {
namespace {

using core::Rng;

TEST(Rng, SameSeedSameStreamOnEveryPlatform) {
  // Pinned outputs: the generator is ours, so these never change.
  Rng rng(7);
  const std::uint64_t first = rng.next(), second = rng.next();
  Rng again(7);
  EXPECT_EQ(again.next(), first);
  EXPECT_EQ(again.next(), second);
  EXPECT_EQ(first, 12923355070828475994ull);
  EXPECT_EQ(second, 5142052590334782674ull);
  EXPECT_NE(Rng(8).next(), first);
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng rng(1);
  std::vector<int> counts(10, 0);
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const auto k = rng.below(10);
    ASSERT_LT(k, 10u);
    ++counts[k];
  }
  for (const int c : counts) EXPECT_NEAR(c, 10000, 500);  // about 5 standard deviations
}

TEST(SeedStream, StreamsAndIndicesDrawDistinctSeedsAndTheSameSeedAgain) {
  std::set<std::uint64_t> seeds;
  for (const auto stream : {core::SeedStream::layer_samples, core::SeedStream::template_build,
                            core::SeedStream::task_poses, core::SeedStream::path_smoothing})
    for (std::uint64_t index = 0; index < 4; ++index) seeds.insert(core::derive_seed(7, stream, index));
  EXPECT_EQ(seeds.size(), 16u);
  EXPECT_EQ(core::derive_seed(7, core::SeedStream::task_poses, 2),
            core::derive_seed(7, core::SeedStream::task_poses, 2));
  EXPECT_NE(core::derive_seed(7, core::SeedStream::task_poses), core::derive_seed(8, core::SeedStream::task_poses));
}

}  // namespace
}  // namespace itplan::test
