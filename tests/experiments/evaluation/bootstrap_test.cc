#include "experiments/evaluation/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace placegrasp {
namespace {

// Four scenarios of one grasp each, three successful. A resample's rate is k/4 with
// k ~ Binomial(4, 3/4): P(k ≤ 0) = 1/256 and P(k ≤ 1) = 13/256 straddle 2.5 %, so the lower
// bound is 1/4; P(k = 4) = 81/256 > 2.5 %, so the upper bound is 1.
TEST(ClusteredBootstrap, MatchesAHandComputedCase) {
  const RateInterval r = ClusteredBootstrap({{1, 1}, {1, 1}, {0, 1}, {1, 1}}, 20000, 7);
  EXPECT_EQ(r.hits, 3);
  EXPECT_EQ(r.total, 4);
  EXPECT_DOUBLE_EQ(r.rate, 0.75);
  EXPECT_DOUBLE_EQ(r.low, 0.25);
  EXPECT_DOUBLE_EQ(r.high, 1.0);
}

// Scenarios, not grasps, are resampled: two scenarios at the same rate give no spread however
// many grasps they hold, while the same grasps as independent scenarios would.
TEST(ClusteredBootstrap, ResamplesScenariosWhole) {
  const RateInterval same = ClusteredBootstrap({{6, 12}, {3, 6}}, 2000, 1);
  EXPECT_DOUBLE_EQ(same.low, 0.5);
  EXPECT_DOUBLE_EQ(same.high, 0.5);
  const RateInterval split = ClusteredBootstrap({{12, 12}, {0, 12}}, 2000, 1);
  EXPECT_DOUBLE_EQ(split.rate, 0.5);
  EXPECT_DOUBLE_EQ(split.low, 0.0);
  EXPECT_DOUBLE_EQ(split.high, 1.0);
}

TEST(ClusteredBootstrap, IsSeededAndSkipsEmptyDraws) {
  const std::vector<std::pair<long, long>> clusters = {{0, 0}, {2, 3}, {5, 9}, {1, 4}};
  const RateInterval a = ClusteredBootstrap(clusters, 500, 3),
                     b = ClusteredBootstrap(clusters, 500, 3);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, a.rate);
  EXPECT_GE(a.high, a.rate);
  EXPECT_TRUE(std::isnan(ClusteredBootstrap({{0, 0}}, 10, 1).rate));
}

TEST(ClusteredBootstrap, RefusesBadInput) {
  EXPECT_THROW(ClusteredBootstrap({{2, 1}}, 10, 1), std::invalid_argument);
  EXPECT_THROW(ClusteredBootstrap({{1, 1}}, 0, 1), std::invalid_argument);
  EXPECT_THROW(ClusteredBootstrap({{1, 1}}, 10, 1, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
