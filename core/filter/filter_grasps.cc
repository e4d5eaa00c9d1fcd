#include "core/filter/filter_grasps.h"

#include <tbb/parallel_for.h>

#include <stdexcept>

#include "core/util/wall_clock.h"

namespace placegrasp {
namespace {

GraspDecision DecideGrasp(const Grasp& grasp, const Eigen::Isometry3d& X_WO0,
                          const ClearanceChecker& checker, const PlacementSearch& search) {
  GraspDecision decision;
  const PreparedGripper gripper = checker.Prepare(grasp.width);
  decision.pick_clearance = checker.Clearance(gripper, grasp.X_WG, &decision.pick_queries);
  if (decision.pick_clearance < checker.d_safe()) {
    decision.verdict = GraspVerdict::kPickCollision;
    return decision;
  }
  const auto start = std::chrono::steady_clock::now();
  decision.search = search.Search(PickedGrasp{grasp, X_WO0, checker, gripper});
  decision.search.seconds = SecondsSince(start);
  decision.searched = true;
  decision.verdict =
      decision.search.feasible() ? GraspVerdict::kOk : GraspVerdict::kNoFeasiblePlacement;
  return decision;
}

}  // namespace

int SelectMaxQuality(const std::vector<Grasp>& grasps,
                     const std::vector<GraspDecision>& decisions) {
  int selected = -1;
  for (size_t i = 0; i < grasps.size(); ++i) {
    if (decisions[i].feasible() && (selected < 0 || grasps[i].quality > grasps[selected].quality)) {
      selected = static_cast<int>(i);
    }
  }
  return selected;
}

FilterResult FilterGrasps(const std::vector<Grasp>& grasps, const Eigen::Isometry3d& X_WO0,
                          const ClearanceChecker& checker, const PlacementSearch& search,
                          ProgressBar* progress) {
  if (!search.available()) throw std::invalid_argument(search.unavailable_reason());
  const auto start = std::chrono::steady_clock::now();
  FilterResult result;
  result.decisions.resize(grasps.size());
  const auto decide = [&](size_t i) {
    result.decisions[i] = DecideGrasp(grasps[i], X_WO0, checker, search);
    if (progress) progress->Advance();
  };
  if (search.thread_safe()) {
    tbb::parallel_for(size_t{0}, grasps.size(), decide);
  } else {
    for (size_t i = 0; i < grasps.size(); ++i) decide(i);
  }
  result.selected = SelectMaxQuality(grasps, result.decisions);
  result.seconds = SecondsSince(start);
  return result;
}

}  // namespace placegrasp
