#include "core/rng.h"

#include <gtest/gtest.h>

namespace eugene::core {
namespace {

TEST(Rng, SameSeedAndStageGiveTheSameStream) {
  Rng a = Rng::stream(7, "plan", 0);
  Rng b = Rng::stream(7, "plan", 0);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, StagesAndActorsGetIndependentStreams) {
  Rng plan = Rng::stream(7, "plan", 0);
  Rng tune = Rng::stream(7, "tune", 0);
  Rng other_actor = Rng::stream(7, "plan", 1);
  const auto first = plan.next_u64();
  EXPECT_NE(first, tune.next_u64());
  EXPECT_NE(first, other_actor.next_u64());
}

TEST(Rng, UniformStaysInRangeWithTheRightMean) {
  Rng rng(42);
  double sum = 0.0;
  constexpr int kCount = 100000;
  for (int i = 0; i < kCount; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
  }
  EXPECT_NEAR(sum / kCount, 0.5, 0.02);
}

TEST(Rng, BelowCoversEveryValueEvenly) {
  Rng rng(3);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) ++counts[rng.below(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng rng(9);
  double sum = 0.0, sum_sq = 0.0;
  constexpr int kCount = 100000;
  for (int i = 0; i < kCount; ++i) {
    const double x = rng.normal();
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_NEAR(sum / kCount, 0.0, 0.02);
  EXPECT_NEAR(sum_sq / kCount, 1.0, 0.02);
}

}  // namespace
}  // namespace eugene::core
