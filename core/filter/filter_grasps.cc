#include "core/filter/filter_grasps.h"

#include <tbb/parallel_for.h>

#include <iterator>
#include <stdexcept>

#include "core/util/wall_clock.h"

namespace placegrasp {
namespace {

// The pick part of a decision, on a prepared gripper: kOk when it clears.
GraspDecision DecidePick(const Grasp& grasp, const ClearanceChecker& checker,
                         const PreparedGripper& gripper, const MotionChecker* motions) {
  GraspDecision decision;
  decision.verdict = GraspVerdict::kOk;
  decision.pick_clearance = checker.Clearance(gripper, grasp.X_WG, &decision.pick_queries);
  if (decision.pick_clearance < checker.d_safe()) {
    decision.verdict = GraspVerdict::kPickCollision;
    return decision;
  }
  if (motions) {
    decision.approach = motions->Approach(gripper, grasp.X_WG);
    decision.pick_queries += decision.approach->queries;
    if (!decision.approach->clear) {
      decision.verdict = GraspVerdict::kApproachCollision;
      return decision;
    }
    decision.lift = motions->Lift(gripper, grasp.X_WG);
    decision.pick_queries += decision.lift->queries;
    if (!decision.lift->clear) decision.verdict = GraspVerdict::kLiftCollision;
  }
  return decision;
}

GraspDecision DecideGrasp(const Grasp& grasp, const Eigen::Isometry3d& X_WO0,
                          const ClearanceChecker& checker, const PlacementSearch& search,
                          const MotionChecker* motions) {
  const PreparedGripper gripper = checker.Prepare(grasp.width);
  GraspDecision decision = DecidePick(grasp, checker, gripper, motions);
  if (decision.verdict != GraspVerdict::kOk) return decision;
  std::optional<PreparedGripper> released;
  if (motions) released = motions->Released(grasp.width);
  const auto start = std::chrono::steady_clock::now();
  decision.search = search.Search(
      PickedGrasp{grasp, X_WO0, checker, gripper, motions, released ? &*released : nullptr});
  decision.search.seconds = SecondsSince(start);
  decision.searched = true;
  if (decision.search.feasible()) {
    decision.verdict = GraspVerdict::kOk;
  } else if (decision.search.blocked_retreats > 0) {
    decision.verdict = GraspVerdict::kRetreatCollision;
  } else if (decision.search.blocked_legs > 0) {
    decision.verdict = GraspVerdict::kPlaceLegCollision;
  } else {
    decision.verdict = GraspVerdict::kNoFeasiblePlacement;
  }
  return decision;
}

}  // namespace

GraspDecision DecidePick(const Grasp& grasp, const ClearanceChecker& checker,
                         const MotionChecker* motions) {
  return DecidePick(grasp, checker, checker.Prepare(grasp.width), motions);
}

std::vector<long> FilterResult::VerdictCounts() const {
  std::vector<long> counts(std::size(kGraspVerdictNames), 0);
  for (const GraspDecision& d : decisions) ++counts[static_cast<int>(d.verdict)];
  return counts;
}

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
                          const MotionChecker* motions, ProgressBar* progress) {
  if (!search.available()) throw std::invalid_argument(search.unavailable_reason());
  const auto start = std::chrono::steady_clock::now();
  FilterResult result;
  result.decisions.resize(grasps.size());
  const auto decide = [&](size_t i) {
    result.decisions[i] = DecideGrasp(grasps[i], X_WO0, checker, search, motions);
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
