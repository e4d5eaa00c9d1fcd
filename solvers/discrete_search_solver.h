#pragma once

#include "solvers/placement_solver.h"

namespace placegrasp {

/// The paper's search: the placing set sampled at SolverOptions::discrete_steps (empty: the
/// set's own steps), the first factor fastest, each placement decided by the verifying checker
/// until one clears (exists semantics). The same decisions as RunDiscreteFilter at those
/// steps; `start` is not used. An infeasible answer carries no θ.
class DiscreteSearchSolver final : public PlacementSolver {
 public:
  explicit DiscreteSearchSolver(SolverOptions options) : options_(std::move(options)) {}
  std::string name() const override { return "discrete"; }

 protected:
  SolverResult Search(const PlacementProblem& problem, const Eigen::VectorXd& start) const override;

 private:
  SolverOptions options_;
};

}  // namespace placegrasp
