#include "experiments/evaluation/paper_metrics.h"

#include <algorithm>

namespace placegrasp {

std::vector<int> ExecutedGrasps(const std::vector<Grasp>& grasps, const std::vector<char>& feasible,
                                int top_k) {
  std::vector<int> order;
  for (size_t i = 0; i < grasps.size(); ++i) {
    if (feasible[i]) order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return grasps[a].quality > grasps[b].quality; });
  if (static_cast<int>(order.size()) > top_k) order.resize(std::max(0, top_k));
  return order;
}

MethodScore& MethodScore::operator+=(const MethodScore& o) {
  executed += o.executed, successes += o.successes;
  recall_vanilla_hits += o.recall_vanilla_hits, recall_vanilla_total += o.recall_vanilla_total;
  recall_all_hits += o.recall_all_hits, recall_all_total += o.recall_all_total;
  return *this;
}

MethodScore ScoreMethod(const std::vector<char>& feasible, const std::vector<int>& executed,
                        const std::vector<char>& successful,
                        const std::vector<int>& vanilla_executed) {
  MethodScore score;
  score.executed = static_cast<long>(executed.size());
  for (int i : executed) score.successes += successful[i];
  for (int i : vanilla_executed) {
    if (!successful[i]) continue;
    ++score.recall_vanilla_total;
    score.recall_vanilla_hits += feasible[i];
  }
  for (size_t i = 0; i < successful.size(); ++i) {
    if (!successful[i]) continue;
    ++score.recall_all_total;
    score.recall_all_hits += feasible[i];
  }
  return score;
}

}  // namespace placegrasp
