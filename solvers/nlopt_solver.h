#pragma once

#include "solvers/placement_solver.h"

namespace placegrasp {

/// The NLopt algorithms offered (method names nlopt-<name>).
///  slsqp:             gradient-based, with the m per-point inequality constraints;
///  mma, ccsaq:        gradient-based, with one constraint: the Kreisselmeier–Steinhauser soft
///                     minimum of the m, at most 0.5 mm below their minimum (so conservative);
///  cobyla:            derivative-free, same constraints;
///  auglag:            augmented Lagrangian around a bound-constrained L-BFGS;
///  direct:            global DIRECT-L maximising min_j c_j(θ) over the ranges (no gradients,
///                     no constraints), then a local polish by SolverOptions::local when its
///                     best point is still infeasible.
enum class NloptAlgorithm { kSlsqp, kMma, kCcsaq, kCobyla, kAuglag, kDirect };

class NloptSolver final : public PlacementSolver {
 public:
  /// `name` is the method name the registry lists (nlopt-<algorithm>).
  NloptSolver(NloptAlgorithm algorithm, std::string name, SolverOptions options);
  std::string name() const override { return name_; }
  /// DIRECT's polish may use a local solver that is not thread-safe.
  bool thread_safe() const override;

 protected:
  SolverResult Search(const PlacementProblem& problem, const Eigen::VectorXd& start) const override;

 private:
  SolverResult Local(const PlacementProblem& problem, const Eigen::VectorXd& start) const;
  SolverResult Direct(const PlacementProblem& problem, const Eigen::VectorXd& start) const;

  NloptAlgorithm algorithm_;
  std::string name_;
  SolverOptions options_;
};

}  // namespace placegrasp
