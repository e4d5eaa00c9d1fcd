#include "core/placement/branch_and_bound.h"

#include <deque>
#include <stdexcept>
#include <string>

#include "core/grasps/held_grasp.h"

namespace placegrasp {

BranchAndBoundSearch::BranchAndBoundSearch(PlacingSet set,
                                           std::shared_ptr<const SignedDistanceField> upper_field,
                                           std::vector<double> resolution)
    : set_(std::move(set)), upper_field_(std::move(upper_field)) {
  if (!set_.parametrised()) {
    throw std::invalid_argument("branch and bound needs a parametrised placing set");
  }
  if (!upper_field_) throw std::invalid_argument("branch and bound needs an environment field");
  if (resolution.empty()) {
    for (const PlacingFactor& f : set_.factors()) resolution.push_back(f.step);
  }
  if (static_cast<int>(resolution.size()) != set_.dimension()) {
    throw std::invalid_argument("branch and bound: " + std::to_string(resolution.size()) +
                                " resolutions for a placing set of " +
                                std::to_string(set_.dimension()) + " factors");
  }
  for (const double r : resolution) CheckStep(r, "resolution");
  resolution_ = Eigen::Map<const Eigen::VectorXd>(resolution.data(), resolution.size());
}

BranchAndBoundDecision BranchAndBoundSearch::Decide(const PickedGrasp& picked) const {
  const ClearanceChecker& checker = picked.checker;
  const HeldGrasp held(picked.X_WO0, picked.grasp.X_WG);
  BranchAndBoundDecision d;
  SearchOutcome& out = d.outcome;
  std::deque<ParameterCell> open = {ParameterCell::Whole(set_)};
  while (!open.empty()) {
    const ParameterCell cell = std::move(open.front());
    open.pop_front();
    ++d.cells;
    const CellReach reach(set_, cell);
    if (CellCannotClear(*upper_field_, picked.gripper, reach, held.X_OG(), checker.d_safe())) {
      ++d.rejected;
      continue;
    }
    ++out.placements_checked;
    const Eigen::Isometry3d X_WGf = held.GripperAt(reach.centre_pose());
    if (checker.IsClear(picked.gripper, X_WGf, &out.sdf_queries)) {
      Witness w{-1, cell.centre, reach.centre_pose(), X_WGf,
                checker.Clearance(picked.gripper, X_WGf, &out.sdf_queries)};
      if (MotionsClear(picked, &w, &out)) {
        out.witness = w;
        break;
      }
    }
    // Halve the factor widest against its resolution, unless the cell is at the resolution.
    Eigen::Index axis = 0;
    const double widest = (cell.half.array() / resolution_.array()).maxCoeff(&axis);
    if (widest <= 0.5) {
      ++d.undecided;
      continue;
    }
    for (const double side : {-0.5, 0.5}) {
      ParameterCell half = cell;
      half.half[axis] *= 0.5;
      half.centre[axis] += side * cell.half[axis];
      open.push_back(std::move(half));
    }
  }
  out.iterations = static_cast<int>(d.cells);
  const std::string counts = std::to_string(d.cells) + " cells, " + std::to_string(d.rejected) +
                             " rejected for the whole cell";
  if (out.witness) {
    d.verdict = BranchAndBoundVerdict::kFeasible;
    out.status = SearchStatus::kFeasible;
    out.theta = out.witness->theta;
    out.clearance = out.witness->place_clearance;
    out.message = "a cell centre is clear (" + counts + ")";
  } else if (d.undecided == 0) {
    d.verdict = BranchAndBoundVerdict::kInfeasibleCertified;
    out.status = SearchStatus::kInfeasible;
    out.message =
        "infeasible_certified: no placement of the continuous set clears (" + counts + ")";
  } else {
    d.verdict = BranchAndBoundVerdict::kUndecidedBelowResolution;
    out.status = SearchStatus::kInfeasible;
    out.message = "undecided_below_resolution: " + std::to_string(d.undecided) +
                  " cells at the resolution neither clear nor rejected (" + counts + ")";
  }
  return d;
}

}  // namespace placegrasp
