#pragma once

#include "solvers/placement_solver.h"

namespace placegrasp {

/// Ceres as a bound-constrained least-squares feasibility search: one hinge residual per
/// constraint point, r_j(θ) = max(0, target − c_j(θ)) with target = TargetMargin(problem), so
/// the cost ½ Σ r_j² is zero exactly when every constraint clears by the target. Trust-region
/// Levenberg-Marquardt with sparse normal Cholesky solves through SuiteSparse (CHOLMOD). The
/// problem's objective is not used: least squares cannot express it.
class CeresSolver final : public PlacementSolver {
 public:
  explicit CeresSolver(SolverOptions options) : options_(std::move(options)) {}
  std::string name() const override { return "ceres"; }

 protected:
  SolverResult Search(const PlacementProblem& problem, const Eigen::VectorXd& start) const override;

 private:
  SolverOptions options_;
};

}  // namespace placegrasp
