#include "solvers/hybrid_solver.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "solvers/placement_methods.h"

namespace placegrasp {

HybridSolver::HybridSolver(SolverOptions options) : options_(std::move(options)) {
  local_ = MakeLocalRefiner(options_, name());
  if (!local_) {
    throw std::invalid_argument("the hybrid's local solver must be a continuous method, got '" +
                                options_.local + "'");
  }
}

bool HybridSolver::available() const { return local_->available(); }
std::string HybridSolver::unavailable_reason() const { return local_->unavailable_reason(); }

SolverResult HybridSolver::Search(const PlacementProblem& problem,
                                  const Eigen::VectorXd& /*start*/) const {
  const auto start_time = std::chrono::steady_clock::now();
  std::vector<double> steps = options_.discrete_steps;
  if (steps.empty()) {
    for (const PlacingFactor& f : problem.placing_set().factors()) steps.push_back(2 * f.step);
  }
  struct Seed {
    Eigen::VectorXd theta;
    double smallest;
  };
  std::vector<Seed> seeds;
  SolverResult result;
  ThetaGrid grid = problem.placing_set().Grid(steps);
  for (Eigen::VectorXd theta; grid.Next(&theta);) {
    const int index = result.iterations++;
    // The checker decides each seed exactly as the discrete search would, so the hybrid is
    // never worse than the discrete search at the seeds' steps.
    if (problem.VerifiedFeasible(theta)) {
      result.status = SearchStatus::kFeasible;
      result.theta = theta;
      result.message = "seed " + std::to_string(index) + " is clear";
      return result;
    }
    seeds.push_back({theta, 0.0});
  }
  // Ranked only now that refinement is needed: a seed's smallest constraint costs a field query
  // per constraint point, a seed's check a few dozen.
  for (Seed& seed : seeds) seed.smallest = problem.SmallestConstraint(seed.theta);
  const size_t refined = std::min<size_t>(options_.starts, seeds.size());
  std::partial_sort(seeds.begin(), seeds.begin() + refined, seeds.end(),
                    [](const Seed& a, const Seed& b) { return a.smallest > b.smallest; });
  result.status = SearchStatus::kInfeasible;
  result.message = "no seed is clear";
  for (size_t s = 0; s < refined; ++s) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    if (elapsed > options_.max_seconds) {
      result.status = SearchStatus::kLimitReached;
      result.message += "; max_seconds reached";
      break;
    }
    const SolverResult local = local_->Solve(problem, seeds[s].theta);
    result.iterations += local.iterations;
    result.message = "refined seed " + std::to_string(s + 1) + " of " + std::to_string(refined) +
                     " with " + local_->name() + ": " + local.message;
    if (result.theta.size() == 0) result.theta = local.theta;
    if (local.feasible()) {
      result.status = SearchStatus::kFeasible;
      result.theta = local.theta;
      return result;
    }
  }
  return result;
}

}  // namespace placegrasp
