#pragma once

#include <memory>

#include "core/placement/placement_search.h"
#include "solvers/placement_solver.h"

namespace placegrasp {

/// How often a continuous search solves one grasp's problem: once, and with motion checks again
/// each time the verification finds the answer's motion blocked where no pose is constrained yet.
inline constexpr int kMotionRounds = 4;

/// A continuous backend as a PlacementSearch: for each grasp it builds the PlacementProblem
/// (Eq. 1b, 1d, 1e) over the parametrised set with the constraints read from `field`, and lets
/// the solver search θ; the witness is the solver's verified θ (placement_index −1). With motion
/// checks, a verified answer whose place leg or retreat is blocked gets the poses around the
/// blocked one as constraints (ConstrainMotions) and is solved again from there, up to
/// kMotionRounds solves.
class ContinuousSearch final : public PlacementSearch {
 public:
  /// @throws std::invalid_argument when the set is not parametrised or the problem options are
  /// wrong for it.
  ContinuousSearch(std::unique_ptr<PlacementSolver> solver, const PlacingSet& set,
                   std::shared_ptr<const SignedDistanceField> field,
                   PlacementProblemOptions problem);
  std::string name() const override { return solver_->name(); }
  bool available() const override { return solver_->available(); }
  std::string unavailable_reason() const override { return solver_->unavailable_reason(); }
  bool thread_safe() const override { return solver_->thread_safe(); }
  SearchOutcome Search(const PickedGrasp& grasp) const override;

 private:
  std::unique_ptr<PlacementSolver> solver_;
  PlacingSet set_;
  std::shared_ptr<const SignedDistanceField> field_;
  PlacementProblemOptions problem_;
};

}  // namespace placegrasp
