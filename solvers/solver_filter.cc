#include "solvers/solver_filter.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <stdexcept>

namespace placegrasp {
namespace {

SolvedGrasp DecideGrasp(const Grasp& grasp, const PlacingSet& set, const Eigen::Isometry3d& X_WO0,
                        const ClearanceChecker& checker,
                        const std::shared_ptr<const SignedDistanceField>& field,
                        const PlacementSolver& solver, const PlacementProblemOptions& options) {
  SolvedGrasp out;
  GraspDecision& decision = out.decision;
  const PreparedGripper gripper = checker.Prepare(grasp.width);
  decision.pick_clearance = checker.Clearance(gripper, grasp.X_WG, &decision.sdf_queries);
  if (decision.pick_clearance < checker.d_safe()) {
    decision.verdict = GraspVerdict::kPickCollision;
    out.result.message = "pick collision: the search did not run";
    return out;
  }
  const PlacementProblem problem(set, X_WO0, grasp.X_WG, checker, gripper, field, options);
  out.result = solver.Solve(problem);
  const SolverResult& r = out.result;
  decision.solver_status = ToString(r.status);
  decision.iterations = r.iterations;
  decision.placements_checked = r.iterations;
  decision.sdf_queries += r.sdf_evaluations;
  decision.verdict = r.feasible() ? GraspVerdict::kOk : GraspVerdict::kNoFeasiblePlacement;
  if (r.feasible()) {
    decision.witness = Witness{-1, r.theta, problem.ObjectPose(r.theta),
                               problem.GripperPose(r.theta), r.clearance};
  }
  return out;
}

}  // namespace

DiscreteFilterResult RunSolverFilter(const std::vector<Grasp>& grasps, const PlacingSet& set,
                                     const Eigen::Isometry3d& X_WO0,
                                     const ClearanceChecker& checker,
                                     std::shared_ptr<const SignedDistanceField> field,
                                     const PlacementSolver& solver,
                                     const PlacementProblemOptions& problem_options,
                                     std::vector<SolvedGrasp>* solved) {
  if (!solver.available()) throw std::invalid_argument(solver.unavailable_reason());
  if (!set.parametrised()) {
    throw std::invalid_argument("method '" + solver.name() +
                                "' needs a parametrised placing set (factors with ranges); this "
                                "scene's is a list of poses: use --method discrete");
  }
  problem_options.Validate(set.dimension());
  const auto start = std::chrono::steady_clock::now();
  std::vector<SolvedGrasp> results(grasps.size());
  tbb::parallel_for(size_t{0}, grasps.size(), [&](size_t i) {
    results[i] = DecideGrasp(grasps[i], set, X_WO0, checker, field, solver, problem_options);
  });
  DiscreteFilterResult filter;
  for (size_t i = 0; i < grasps.size(); ++i) {
    filter.decisions.push_back(results[i].decision);
    if (results[i].decision.feasible() &&
        (filter.selected < 0 || grasps[i].quality > grasps[filter.selected].quality)) {
      filter.selected = static_cast<int>(i);
    }
  }
  filter.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (solved) *solved = std::move(results);
  return filter;
}

}  // namespace placegrasp
