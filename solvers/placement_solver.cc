#include "solvers/placement_solver.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/util/invalid_field.h"

namespace placegrasp {

void SolverOptions::Validate() const {
  if (max_iterations < 1) {
    throw InvalidField("max_iterations",
                       "must be at least 1, got " + std::to_string(max_iterations));
  }
  RequirePositive(max_seconds, "max_seconds");
  RequirePositive(tolerance, "tolerance");
  for (double step : discrete_steps) CheckStep(step, "discrete_steps");
  if (starts < 1) throw InvalidField("starts", "must be at least 1, got " + std::to_string(starts));
}

std::string FormatTheta(const Eigen::VectorXd& theta) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (int i = 0; i < theta.size(); ++i) s << (i ? ", " : "") << theta[i];
  s << "]";
  return s.str();
}

bool NothingLeftToGain(const PlacementProblem& problem, double smallest_constraint) {
  switch (problem.options().objective) {
    case PlacementObjective::kFeasibility:
      return smallest_constraint >= 0;
    case PlacementObjective::kMaxMargin:
      return smallest_constraint >= problem.options().margin_cap;
    case PlacementObjective::kClosestToPreferred:
      return false;
  }
  return false;
}

double TargetMargin(const PlacementProblem& problem) {
  const double cap = problem.options().margin_cap;
  return std::isfinite(cap) ? cap : 1e-3;
}

Eigen::VectorXd ClampToRanges(const PlacementProblem& problem, const Eigen::VectorXd& theta) {
  const PlacingSet& set = problem.placing_set();
  return theta.cwiseMax(set.LowerBounds()).cwiseMin(set.UpperBounds());
}

SolverResult ClassifyPoint(const PlacementProblem& problem, const Eigen::VectorXd& theta,
                           int iterations, bool hit_limit, const std::string& message) {
  SolverResult result;
  result.theta = ClampToRanges(problem, theta);
  result.iterations = iterations;
  const double smallest = result.theta.allFinite() ? problem.SmallestConstraint(result.theta)
                                                   : -std::numeric_limits<double>::infinity();
  std::ostringstream m;
  m << message << "; smallest constraint " << smallest << " m at θ = " << FormatTheta(result.theta);
  result.message = m.str();
  if (smallest >= -kConstraintTolerance) {
    result.status = SearchStatus::kFeasible;
  } else {
    result.status = hit_limit ? SearchStatus::kLimitReached : SearchStatus::kInfeasible;
  }
  return result;
}

SolverResult PlacementSolver::Solve(const PlacementProblem& problem,
                                    const Eigen::VectorXd& start) const {
  const auto start_time = std::chrono::steady_clock::now();
  const long evaluations_before = problem.sdf_evaluations();
  SolverResult result;
  if (!available()) {
    result.status = SearchStatus::kFailed;
    result.message = unavailable_reason();
  } else if (start.size() != 0 && start.size() != problem.num_parameters()) {
    throw std::invalid_argument("a start θ needs " + std::to_string(problem.num_parameters()) +
                                " values, got " + std::to_string(start.size()));
  } else {
    result = Search(problem, start.size() ? ClampToRanges(problem, start) : problem.CentreTheta());
  }
  result.clearance = std::numeric_limits<double>::quiet_NaN();
  if (result.theta.size() == problem.num_parameters() && result.theta.allFinite()) {
    result.clearance = problem.VerifiedClearance(result.theta);
    const std::string refusal = problem.VerificationFailure(result.theta);
    const bool verified = refusal.empty();
    if (!result.feasible() && verified) {
      // The backend stopped short of its own constraints (which ask for a buffer beyond the
      // check), yet the check accepts its point: the check decides.
      result.status = SearchStatus::kFeasible;
      result.message += "; the verifying check accepts this θ";
    } else if (result.feasible() && !verified) {
      std::ostringstream m;
      m.precision(17);
      m << name() << " ended at θ = " << FormatTheta(result.theta)
        << ", which meets its constraints, but the verifying check refuses it: " << refusal
        << " (clearance at g_f " << result.clearance << " m against d_safe " << problem.d_safe()
        << " m)";
      result.status = SearchStatus::kRejectedByVerification;
      result.message = m.str();
    }
  } else if (result.feasible()) {
    result.status = SearchStatus::kFailed;
    result.message = name() + " claimed a placement without a valid θ";
  }
  result.sdf_evaluations = problem.sdf_evaluations() - evaluations_before;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace placegrasp
