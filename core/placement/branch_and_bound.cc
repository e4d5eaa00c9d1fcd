#include "core/placement/branch_and_bound.h"

#include <deque>
#include <stdexcept>
#include <string>

#include "core/grasps/held_grasp.h"

namespace placegrasp {

BranchAndBoundSearch::BranchAndBoundSearch(PlacingSet set,
                                           std::shared_ptr<const SignedDistanceField> upper_field,
                                           std::vector<double> resolution,
                                           std::shared_ptr<const ObjectClearanceChecker> object)
    : set_(std::move(set)), upper_field_(std::move(upper_field)), object_(std::move(object)) {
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
  for (int i = 0; i < set_.dimension(); ++i) {
    samples_.push_back(set_.factors()[i].Samples(resolution[i]));
  }
  set_upper_ = set_.UpperBounds();
}

std::optional<Witness> BranchAndBoundSearch::WitnessAt(const PickedGrasp& picked,
                                                       const Eigen::VectorXd& theta,
                                                       const Eigen::Isometry3d& X_WOf,
                                                       SearchOutcome* out,
                                                       CollisionHint* hint) const {
  ++out->placements_checked;
  const Eigen::Isometry3d X_WGf = HeldGrasp(picked.X_WO0, picked.grasp.X_WG).GripperAt(X_WOf);
  if (!picked.checker.IsClear(picked.gripper, X_WGf, &out->sdf_queries, hint)) return std::nullopt;
  Witness w{-1, theta, X_WOf, X_WGf,
            picked.checker.Clearance(picked.gripper, X_WGf, &out->sdf_queries)};
  const ObjectClearance object = object_ ? object_->Check(X_WOf) : ObjectClearance{true};
  w.object_clearance = object.at_place, w.object_leg_clearance = object.along_leg;
  if (!object.clear || !MotionsClear(picked, &w, out)) return std::nullopt;
  return w;
}

std::optional<Witness> BranchAndBoundSearch::SampleWitness(const PickedGrasp& picked,
                                                           const ParameterCell& cell,
                                                           SearchOutcome* out,
                                                           CollisionHint* hint) const {
  // Per factor, the samples in the cell, each in one cell only: [lower, upper), closed at the
  // set's upper end; borders are compared with a tolerance of 1e-9 of the width, since halving
  // puts them off by rounding.
  const int n = set_.dimension();
  std::vector<std::vector<double>> inside(n);
  for (int i = 0; i < n; ++i) {
    const double tolerance = 1e-9 * cell.half[i];
    const double lower = cell.centre[i] - cell.half[i], upper = cell.centre[i] + cell.half[i];
    const bool last = upper >= set_upper_[i] - tolerance;
    for (const double v : samples_[i]) {
      if (v >= lower - tolerance && (v < upper - tolerance || (last && v <= upper + tolerance))) {
        inside[i].push_back(v);
      }
    }
    if (inside[i].empty()) return std::nullopt;
  }
  ThetaGrid grid(std::move(inside));
  for (Eigen::VectorXd theta; grid.Next(&theta);) {
    if (std::optional<Witness> w = WitnessAt(picked, theta, set_.Pose(theta), out, hint)) {
      return w;
    }
  }
  return std::nullopt;
}

BranchAndBoundDecision BranchAndBoundSearch::Decide(const PickedGrasp& picked) const {
  const HeldGrasp held(picked.X_WO0, picked.grasp.X_WG);
  BranchAndBoundDecision d;
  SearchOutcome& out = d.outcome;
  std::deque<ParameterCell> open = {ParameterCell::Whole(set_)};
  CollisionHint hint;
  while (!open.empty()) {
    const ParameterCell cell = std::move(open.front());
    open.pop_front();
    ++d.cells;
    const CellReach reach(set_, cell);
    if (CellCannotClear(*upper_field_, picked.gripper, reach, held.X_OG(),
                        picked.checker.d_safe())) {
      ++d.rejected;
      continue;
    }
    // Halve the factor widest against its resolution, unless the cell is at the resolution,
    // where its samples are checked instead of its centre.
    Eigen::Index axis = 0;
    const double widest = (cell.half.array() / resolution_.array()).maxCoeff(&axis);
    if (widest <= 0.5) {
      if ((out.witness = SampleWitness(picked, cell, &out, &hint))) break;
      ++d.undecided;
      continue;
    }
    if ((out.witness = WitnessAt(picked, cell.centre, reach.centre_pose(), &out, &hint))) break;
    for (const double side : {-0.5, 0.5}) {
      ParameterCell half = cell;
      half.half[axis] *= 0.5;
      half.centre[axis] += side * cell.half[axis];
      open.push_back(std::move(half));
    }
  }
  out.iterations = static_cast<int>(d.cells);
  d.verdict = out.witness        ? BranchAndBoundVerdict::kFeasible
              : d.undecided == 0 ? BranchAndBoundVerdict::kInfeasibleCertified
                                 : BranchAndBoundVerdict::kUndecidedBelowResolution;
  out.certificate = ToString(d.verdict);
  const std::string counts = std::to_string(d.cells) + " cells, " + std::to_string(d.rejected) +
                             " rejected for the whole cell";
  if (out.witness) {
    out.status = SearchStatus::kFeasible;
    out.theta = out.witness->theta;
    out.clearance = out.witness->place_clearance;
    out.message = "a placement in a cell is clear (" + counts + ")";
  } else if (d.undecided == 0) {
    out.status = SearchStatus::kInfeasible;
    out.message =
        "infeasible_certified: no placement of the continuous set clears (" + counts + ")";
  } else {
    out.status = SearchStatus::kInfeasible;
    out.message = "undecided_below_resolution: " + std::to_string(d.undecided) +
                  " cells at the resolution neither clear nor rejected (" + counts + ")";
  }
  return d;
}

}  // namespace placegrasp
