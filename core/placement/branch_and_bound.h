#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/placement/cell_bound.h"
#include "core/placement/object_clearance.h"
#include "core/placement/placement_search.h"
#include "core/placement/placing_set.h"

namespace placegrasp {

/// How a branch and bound over S_f ended for one grasp.
enum class BranchAndBoundVerdict {
  kFeasible,                  ///< a cell centre cleared (Eq. 1d) with its motions: the witness
  kInfeasibleCertified,       ///< every cell rejected by (K4): no x_f in the continuous S_f clears
  kUndecidedBelowResolution,  ///< no witness, but some cells at the resolution stayed open
};
inline constexpr EnumName<BranchAndBoundVerdict> kBranchAndBoundVerdictNames[] = {
    {BranchAndBoundVerdict::kFeasible, "feasible"},
    {BranchAndBoundVerdict::kInfeasibleCertified, "infeasible_certified"},
    {BranchAndBoundVerdict::kUndecidedBelowResolution, "undecided_below_resolution"}};
inline const char* ToString(BranchAndBoundVerdict verdict) {
  return NameOf(kBranchAndBoundVerdictNames, verdict);
}

struct BranchAndBoundDecision {
  BranchAndBoundVerdict verdict = BranchAndBoundVerdict::kUndecidedBelowResolution;
  SearchOutcome outcome;  ///< feasible with its witness, or infeasible saying which of the two
  long cells = 0, rejected = 0, undecided = 0;
};

/// Branch and bound over θ of a parametrised placing set (issue 22). Cells are taken coarse
/// first (a queue, from the whole set): a cell that (K4) proves cannot clear is dropped; a cell
/// whose centre clears (the checker's verdict, with the motion checks and, when given, the
/// object's check at x_f and along its place leg) ends the search with that centre as the
/// witness; any other cell is halved along the factor whose half width is largest against its
/// resolution, until every half width is at most half the resolution. There the set's samples
/// at the resolution that lie in the cell (PlacingSet::Sample's lattice) are checked as the
/// discrete search checks them, and the cell stays undecided when none is a witness. So every
/// grasp that the discrete search at the resolution finds feasible is found: its clear sample
/// lies in no rejected cell.
///
/// Rejections need the field's upper bounds (SignedDistanceField::UpperBound): over a sensed
/// field none are certified, and every open cell ends undecided. The bound is the gripper's: a
/// set where only the object is blocked ends undecided, never certified. The outcome's
/// `certificate` names the verdict.
class BranchAndBoundSearch final : public PlacementSearch {
 public:
  /// `resolution`: one cell side per factor (empty: each factor's step), below which cells are
  /// not split, and the steps of the samples checked in cells at it. `upper_field`: the environment
  /// field whose UpperBound rejects cells (the run's grid or its exact field). `object` (optional):
  /// the object's check, which a witness must pass too.
  /// @throws std::invalid_argument for a pose list, a wrong number of resolutions, a
  /// non-positive one, or a null field.
  BranchAndBoundSearch(PlacingSet set, std::shared_ptr<const SignedDistanceField> upper_field,
                       std::vector<double> resolution = {},
                       std::shared_ptr<const ObjectClearanceChecker> object = nullptr);
  std::string name() const override { return "bnb"; }
  SearchOutcome Search(const PickedGrasp& grasp) const override { return Decide(grasp).outcome; }
  BranchAndBoundDecision Decide(const PickedGrasp& grasp) const;

 private:
  /// A witness at θ (`X_WOf` its pose) when g_f clears, the object too and the motions; counts
  /// the work into `out`.
  std::optional<Witness> WitnessAt(const PickedGrasp& picked, const Eigen::VectorXd& theta,
                                   const Eigen::Isometry3d& X_WOf, SearchOutcome* out,
                                   CollisionHint* hint) const;
  /// The first of the resolution's samples inside `cell` that is a witness.
  std::optional<Witness> SampleWitness(const PickedGrasp& picked, const ParameterCell& cell,
                                       SearchOutcome* out, CollisionHint* hint) const;

  PlacingSet set_;
  std::shared_ptr<const SignedDistanceField> upper_field_;
  Eigen::VectorXd resolution_;
  std::vector<std::vector<double>> samples_;  ///< per factor, its samples at the resolution
  Eigen::VectorXd set_upper_;
  std::shared_ptr<const ObjectClearanceChecker> object_;
};

}  // namespace placegrasp
