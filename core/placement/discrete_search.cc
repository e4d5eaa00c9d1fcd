#include "core/placement/discrete_search.h"

#include <limits>
#include <stdexcept>

#include "core/grasps/held_grasp.h"
#include "core/util/invalid_field.h"

namespace placegrasp {

void CheckFullMapSize(size_t grasps, size_t placements) {
  const double poses = static_cast<double>(grasps) * static_cast<double>(placements);
  if (poses > kMaxFullMapPoses) {
    throw InvalidField(
        "all_placements",
        "would check " + std::to_string(grasps) + " grasps x " + std::to_string(placements) +
            " placements = " + std::to_string(static_cast<long long>(poses)) +
            " gripper poses, more than the cap of " +
            std::to_string(static_cast<long long>(kMaxFullMapPoses)) +
            "; use larger steps or fewer grasps, or stop at the first feasible placement");
  }
}

DiscreteSearch::DiscreteSearch(std::vector<Placement> placements, bool all_placements,
                               std::vector<ObjectClearance> object)
    : placements_(std::move(placements)),
      all_placements_(all_placements),
      object_(std::move(object)) {
  if (!object_.empty() && object_.size() != placements_.size()) {
    throw std::invalid_argument("the object's verdicts must be one per placement");
  }
  object_blocked_ = ObjectClearanceChecker::CountBlocked(object_);
}

SearchOutcome DiscreteSearch::Search(const PickedGrasp& picked) const {
  const ClearanceChecker& checker = picked.checker;
  const HeldGrasp held(picked.X_WO0, picked.grasp.X_WG);
  SearchOutcome out;
  double best = -std::numeric_limits<double>::infinity();
  if (all_placements_) out.feasible_placements = 0;
  CollisionHint hint;
  for (size_t k = 0; k < placements_.size(); ++k) {
    const Placement& placement = placements_[k];
    if (!object_.empty() && !object_[k].clear) continue;
    ++out.placements_checked;
    const Eigen::Isometry3d X_WGf = held.GripperAt(placement.X_WOf);
    // IsClear(...) == (Clearance(...) ≥ d_safe); the hint makes colliding poses cheap.
    if (!checker.IsClear(picked.gripper, X_WGf, &out.sdf_queries, &hint)) continue;
    Witness candidate{placement.index, placement.theta, placement.X_WOf, X_WGf,
                      checker.Clearance(picked.gripper, X_WGf, &out.sdf_queries)};
    if (!object_.empty()) {
      candidate.object_clearance = object_[k].at_place;
      candidate.object_leg_clearance = object_[k].along_leg;
    }
    if (!MotionsClear(picked, &candidate, &out)) continue;
    if (!all_placements_) {
      out.witness = candidate;
      break;
    }
    ++out.feasible_placements;
    if (candidate.place_clearance <= best) continue;
    best = candidate.place_clearance;
    out.witness = candidate;
  }
  out.iterations = static_cast<int>(out.placements_checked);
  if (out.witness) {
    out.status = SearchStatus::kFeasible;
    out.theta = out.witness->theta;
    out.clearance = out.witness->place_clearance;
    out.message = "placement " + std::to_string(out.witness->placement_index) + " of " +
                  std::to_string(placements_.size()) + " is clear";
  } else {
    out.status = SearchStatus::kInfeasible;
    out.message = "none of the " + std::to_string(placements_.size()) + " placements is clear";
    if (object_blocked_ > 0) {
      out.message += " (the object is blocked at " + std::to_string(object_blocked_) + " of them)";
    }
    if (out.blocked_legs + out.blocked_retreats > 0) {
      out.message += std::string(" with its motions: ") + std::to_string(out.blocked_legs) +
                     " clear at g_f have a blocked place leg, " +
                     std::to_string(out.blocked_retreats) + " a blocked retreat";
    }
  }
  return out;
}

}  // namespace placegrasp
