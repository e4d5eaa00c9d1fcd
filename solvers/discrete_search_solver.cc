#include "solvers/discrete_search_solver.h"

#include <chrono>

namespace placegrasp {

SolverResult DiscreteSearchSolver::Search(const PlacementProblem& problem,
                                          const Eigen::VectorXd& /*start*/) const {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options_.max_seconds));
  const std::vector<Placement> placements = problem.placing_set().Sample(options_.discrete_steps);
  SolverResult result;
  for (const Placement& placement : placements) {
    ++result.iterations;
    if (problem.VerifiedFeasible(placement.theta)) {
      result.status = SolverStatus::kFeasible;
      result.theta = placement.theta;
      result.message = "placement " + std::to_string(placement.index) + " of " +
                       std::to_string(placements.size()) + " is clear";
      return result;
    }
    if (result.iterations % 64 == 0 && std::chrono::steady_clock::now() > deadline) {
      result.status = SolverStatus::kLimitReached;
      result.message = "max_seconds reached after " + std::to_string(result.iterations) + " of " +
                       std::to_string(placements.size()) + " placements";
      return result;
    }
  }
  result.status = SolverStatus::kInfeasible;
  result.message = "none of the " + std::to_string(placements.size()) + " placements is clear";
  return result;
}

}  // namespace placegrasp
