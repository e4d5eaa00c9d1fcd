#pragma once

#include <memory>

#include "solvers/placement_solver.h"

namespace placegrasp {

/// Coarse discrete seeds, then continuous refinement (multi-start): the set sampled at
/// SolverOptions::discrete_steps (empty: twice each factor's own step), each seed checked by
/// the verifying checker and ranked by its smallest constraint; when none is clear, the best
/// `starts` seeds are refined by the local solver SolverOptions::local, best first, until one
/// verifies. Never worse than the discrete search at the seeds' steps.
class HybridSolver final : public PlacementSolver {
 public:
  explicit HybridSolver(SolverOptions options);
  std::string name() const override { return "hybrid"; }
  bool available() const override;
  std::string unavailable_reason() const override;
  bool thread_safe() const override { return local_->thread_safe(); }

 protected:
  SolverResult Search(const PlacementProblem& problem, const Eigen::VectorXd& start) const override;

 private:
  SolverOptions options_;
  std::unique_ptr<PlacementSolver> local_;
};

}  // namespace placegrasp
