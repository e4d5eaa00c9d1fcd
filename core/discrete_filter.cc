#include "core/discrete_filter.h"

#include <tbb/parallel_for.h>

#include <chrono>

namespace placegrasp {

const char* ToString(GraspVerdict verdict) {
  switch (verdict) {
    case GraspVerdict::kOk:
      return "ok";
    case GraspVerdict::kPickCollision:
      return "pick_collision";
    case GraspVerdict::kNoFeasiblePlacement:
      return "no_feasible_placement";
  }
  return "?";
}

namespace {

GraspDecision DecideGrasp(const Grasp& grasp, const std::vector<Placement>& placements,
                          const Eigen::Isometry3d& X_WO0, const ClearanceChecker& checker,
                          const DiscreteFilterOptions& options) {
  GraspDecision decision;
  const PreparedGripper gripper = checker.Prepare(grasp.width);
  decision.pick_clearance = checker.Clearance(gripper, grasp.X_WG, &decision.sdf_queries);
  if (decision.pick_clearance < checker.d_safe()) {
    decision.verdict = GraspVerdict::kPickCollision;
    return decision;
  }
  // Non-slippage (Eq. 1b): g_f = X_WOf · X_WO0⁻¹ · g0, the grasp fixed in the object.
  const Eigen::Isometry3d X_O0G = X_WO0.inverse() * grasp.X_WG;
  double best = -std::numeric_limits<double>::infinity();
  if (options.all_placements) decision.feasible_placements = 0;
  for (const Placement& placement : placements) {
    ++decision.placements_checked;
    const Eigen::Isometry3d X_WGf = placement.X_WOf * X_O0G;
    if (options.all_placements) {
      const double clearance = checker.Clearance(gripper, X_WGf, &decision.sdf_queries);
      if (clearance < checker.d_safe()) continue;
      ++decision.feasible_placements;
      if (clearance <= best) continue;
      best = clearance;
      decision.witness =
          Witness{placement.index, placement.theta, placement.X_WOf, X_WGf, clearance};
    } else if (checker.IsClear(gripper, X_WGf, &decision.sdf_queries)) {
      decision.witness = Witness{placement.index, placement.theta, placement.X_WOf, X_WGf,
                                 checker.Clearance(gripper, X_WGf, &decision.sdf_queries)};
      break;
    }
  }
  decision.verdict = decision.witness ? GraspVerdict::kOk : GraspVerdict::kNoFeasiblePlacement;
  return decision;
}

}  // namespace

DiscreteFilterResult RunDiscreteFilter(const std::vector<Grasp>& grasps,
                                       const std::vector<Placement>& placements,
                                       const Eigen::Isometry3d& X_WO0,
                                       const ClearanceChecker& checker,
                                       const DiscreteFilterOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DiscreteFilterResult result;
  result.decisions.resize(grasps.size());
  tbb::parallel_for(size_t{0}, grasps.size(), [&](size_t i) {
    result.decisions[i] = DecideGrasp(grasps[i], placements, X_WO0, checker, options);
    if (options.progress) options.progress->Advance();
  });
  for (size_t i = 0; i < grasps.size(); ++i) {
    if (result.decisions[i].feasible() &&
        (result.selected < 0 || grasps[i].quality > grasps[result.selected].quality)) {
      result.selected = static_cast<int>(i);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace placegrasp
