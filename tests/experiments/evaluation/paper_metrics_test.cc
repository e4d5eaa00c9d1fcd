#include "experiments/evaluation/paper_metrics.h"

#include <gtest/gtest.h>

namespace placegrasp {
namespace {

std::vector<Grasp> WithQualities(const std::vector<double>& qualities) {
  std::vector<Grasp> grasps(qualities.size());
  for (size_t i = 0; i < qualities.size(); ++i) grasps[i].id = i, grasps[i].quality = qualities[i];
  return grasps;
}

TEST(PaperMetrics, ExecutedGraspsAreTheBestFeasibleOnesTiesToTheLowerIndex) {
  const auto grasps = WithQualities({0.5, 0.9, 0.9, 0.1, 0.7});
  EXPECT_EQ(ExecutedGrasps(grasps, {1, 1, 1, 1, 1}, 3), (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(ExecutedGrasps(grasps, {1, 0, 1, 1, 0}, 10), (std::vector<int>{2, 0, 3}));
  EXPECT_TRUE(ExecutedGrasps(grasps, {0, 0, 0, 0, 0}, 3).empty());
}

// Six hand-labelled grasps: which succeed (truth) and which a method calls feasible.
TEST(PaperMetrics, SuccessAndBothRecallsOnAHandLabelledSet) {
  const auto grasps = WithQualities({0.9, 0.8, 0.7, 0.6, 0.5, 0.4});
  const std::vector<char> successful = {0, 1, 1, 0, 1, 1};
  const std::vector<char> all(6, 1);
  const std::vector<int> vanilla = ExecutedGrasps(grasps, all, 3);  // 0, 1, 2
  const std::vector<char> ours = {0, 1, 0, 0, 1, 1};
  const std::vector<int> executed = ExecutedGrasps(grasps, ours, 3);  // 1, 4, 5
  const MethodScore s = ScoreMethod(ours, executed, successful, vanilla);
  EXPECT_EQ(s.executed, 3);
  EXPECT_EQ(s.successes, 3);
  EXPECT_EQ(s.recall_vanilla_total, 2);  // grasps 1 and 2 succeed among Vanilla's
  EXPECT_EQ(s.recall_vanilla_hits, 1);   // ours keeps 1, drops 2
  EXPECT_EQ(s.recall_all_total, 4);
  EXPECT_EQ(s.recall_all_hits, 3);
  const MethodScore v = ScoreMethod(all, vanilla, successful, vanilla);
  EXPECT_EQ(v.successes, 2);
  EXPECT_EQ(v.recall_vanilla_hits, 2);
  MethodScore sum = s;
  sum += v;
  EXPECT_EQ(sum.executed, 6);
  EXPECT_EQ(sum.recall_all_hits, 7);
}

}  // namespace
}  // namespace placegrasp
