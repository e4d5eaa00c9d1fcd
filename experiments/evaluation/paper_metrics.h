#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/grasps/grasp.h"

namespace placegrasp {

/// The grasps a method executes (the paper's protocol): its feasible ones by quality, best
/// first (ties to the lower index), at most `top_k`.
std::vector<int> ExecutedGrasps(const std::vector<Grasp>& grasps, const std::vector<char>& feasible,
                                int top_k);

/// One method's counts on one or more scenarios, as the paper defines them. A grasp is
/// successful when the ground truth says it picks and achieves the task.
struct MethodScore {
  long executed = 0, successes = 0;  ///< task success = successes / executed
  /// Recall (the paper's): of Vanilla's executed grasps that are successful, those the method
  /// calls feasible.
  long recall_vanilla_hits = 0, recall_vanilla_total = 0;
  /// Recall over every candidate: of all successful grasps, those the method calls feasible.
  long recall_all_hits = 0, recall_all_total = 0;

  MethodScore& operator+=(const MethodScore& other);
};
/// A score as JSON (a shard's result) and back.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MethodScore, executed, successes, recall_vanilla_hits,
                                   recall_vanilla_total, recall_all_hits, recall_all_total)

/// The score of a method with the given feasibility and executed set, against `successful`
/// (ground truth, per grasp) and Vanilla's executed set.
MethodScore ScoreMethod(const std::vector<char>& feasible, const std::vector<int>& executed,
                        const std::vector<char>& successful,
                        const std::vector<int>& vanilla_executed);

}  // namespace placegrasp
