#include "solvers/continuous_search.h"

#include <stdexcept>

namespace placegrasp {

ContinuousSearch::ContinuousSearch(std::unique_ptr<PlacementSolver> solver, const PlacingSet& set,
                                   std::shared_ptr<const SignedDistanceField> field,
                                   PlacementProblemOptions problem)
    : solver_(std::move(solver)),
      set_(set),
      field_(std::move(field)),
      problem_(std::move(problem)) {
  if (!set_.parametrised()) {
    throw std::invalid_argument("method '" + solver_->name() +
                                "' needs a parametrised placing set (factors with ranges); this "
                                "scene's is a list of poses: use --method discrete");
  }
  problem_.Validate(set_.dimension());
}

SearchOutcome ContinuousSearch::Search(const PickedGrasp& picked) const {
  const PlacementProblem problem(set_, picked.X_WO0, picked.grasp.X_WG, picked.checker,
                                 picked.gripper, field_, problem_);
  const SolverResult r = solver_->Solve(problem);
  SearchOutcome out;
  out.status = r.status;
  out.message = r.message;
  out.theta = r.theta;
  out.clearance = r.clearance;
  out.iterations = r.iterations;
  out.placements_checked = r.iterations;
  out.sdf_queries = r.sdf_evaluations;
  if (r.feasible()) {
    Witness witness{-1, r.theta, problem.ObjectPose(r.theta), problem.GripperPose(r.theta),
                    r.clearance};
    // The segments are verified, not constrained: a blocked one rejects the solver's answer.
    if (MotionsClear(picked, &witness, &out)) {
      out.witness = witness;
    } else {
      out.status = SearchStatus::kRejectedByVerification;
      out.message = std::string("the solver's placement is clear but its ") +
                    (out.blocked_legs > 0 ? "place leg" : "retreat") + " is blocked";
    }
  }
  return out;
}

}  // namespace placegrasp
