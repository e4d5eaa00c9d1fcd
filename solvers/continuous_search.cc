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
  // The exchange method over the motions' poses: solve; where the verification finds the answer's
  // leg or retreat blocked, constrain the poses there too and solve again.
  PlacementMotions motions{picked.motions, picked.released, {}, {}};
  SearchOutcome out;
  SolverResult r;
  std::unique_ptr<PlacementProblem> problem;
  for (int round = 0;; ++round) {
    problem =
        std::make_unique<PlacementProblem>(set_, picked.X_WO0, picked.grasp.X_WG, picked.checker,
                                           picked.gripper, field_, problem_, motions);
    r = solver_->Solve(*problem);
    out.iterations += r.iterations;
    out.sdf_queries += r.sdf_evaluations;
    if (r.status != SearchStatus::kRejectedByVerification || round + 1 == kMotionRounds ||
        !ConstrainMotions(*problem, r.theta, &motions)) {
      break;
    }
  }
  out.status = r.status;
  out.message = r.message;
  out.theta = r.theta;
  out.clearance = r.clearance;
  out.placements_checked = out.iterations;
  if (r.feasible()) {
    // Verified with its motions and the object (PlacementProblem::VerificationFailure); these
    // checks again only report the clearances.
    Witness witness{-1, r.theta, problem->ObjectPose(r.theta), problem->GripperPose(r.theta),
                    r.clearance};
    if (problem_.object) {
      const ObjectClearance object = problem_.object->Check(witness.X_WOf);
      witness.object_clearance = object.at_place;
      witness.object_leg_clearance = object.along_leg;
    }
    if (!MotionsClear(picked, &witness, &out)) {
      throw std::logic_error("a verified placement's motions are blocked");
    }
    out.witness = witness;
  } else if (r.status == SearchStatus::kRejectedByVerification && picked.motions &&
             r.clearance >= picked.checker.d_safe()) {
    // g_f clears: count which motion blocked the answer, as the discrete search does.
    Witness at{-1, r.theta, problem->ObjectPose(r.theta), problem->GripperPose(r.theta),
               r.clearance};
    MotionsClear(picked, &at, &out);
  }
  return out;
}

}  // namespace placegrasp
