#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/placement/placement_problem.h"
#include "core/placement/placement_search.h"

namespace placegrasp {

/// Options shared by the backends; each reads what applies to it.
struct SolverOptions {
  int max_iterations = 200;  ///< per local solve (NLopt: objective evaluations)
  double max_seconds = 2.0;  ///< per grasp, over all starts
  /// Convergence tolerance (relative, on θ and the objective; absolute on constraints, metres).
  double tolerance = 1e-6;
  /// Steps per placing-set factor for the discrete search and the hybrid's seeds; empty means
  /// the run's steps for the discrete search and twice them for the hybrid's seeds.
  std::vector<double> discrete_steps;
  int starts = 3;                     ///< hybrid: seeds refined (best first)
  std::string local = "nlopt-slsqp";  ///< hybrid and nlopt-direct: the local refiner
  /// @throws InvalidField naming the field that is wrong (`local` is checked by the registry).
  void Validate() const;
};

/// What Solve returns: status, message, θ (the feasible point, or the best point seen),
/// the verified clearance at θ (NaN when θ is empty), iterations, field evaluations and time.
struct [[nodiscard]] SolverResult {
  SearchStatus status = SearchStatus::kFailed;
  std::string message;
  Eigen::VectorXd theta;
  double clearance = 0;
  int iterations = 0;
  long sdf_evaluations = 0;
  double seconds = 0;
  bool feasible() const { return status == SearchStatus::kFeasible; }
};

/// One interface for the continuous backends and the hybrid, over one grasp's PlacementProblem
/// (θ in a parametrised S_f); ContinuousSearch makes any of them a PlacementSearch. Solve() wraps
/// the backend's Search() and re-verifies: a backend's kFeasible stands only when
/// PlacementProblem::VerifiedFeasible(θ) holds, else it becomes kRejectedByVerification. So no
/// backend can report an unverified placement. A point the backend did not claim but the check
/// accepts (the constraints' buffer asks for more than the check) is reported feasible: the check
/// decides either way.
class PlacementSolver {
 public:
  virtual ~PlacementSolver() = default;
  virtual std::string name() const = 0;
  /// False when the backend's library was not found at build time; unavailable_reason() then
  /// says what to install.
  virtual bool available() const { return true; }
  virtual std::string unavailable_reason() const { return {}; }
  /// False when solves must not run concurrently (Ipopt's MUMPS).
  virtual bool thread_safe() const { return true; }

  /// Searches from `start` (local backends; empty: the centre of the ranges) and verifies.
  SolverResult Solve(const PlacementProblem& problem, const Eigen::VectorXd& start = {}) const;

 protected:
  /// The backend's own search from `start` (a valid θ). Set status kFeasible when its final θ meets
  /// the problem's constraints (ClassifyPoint does this); Solve() fills clearance, evaluations and
  /// time.
  virtual SolverResult Search(const PlacementProblem& problem,
                              const Eigen::VectorXd& start) const = 0;
};

/// Constraint violation [m] below which a backend's point counts as meeting its constraints
/// (solvers stop within their tolerances of the boundary); far below the problem's buffer, and
/// verification decides in the end.
inline constexpr double kConstraintTolerance = 1e-6;

/// The usual ending of a continuous backend: kFeasible when SmallestConstraint(θ) ≥
/// −kConstraintTolerance, else
/// kLimitReached when `hit_limit`, else kInfeasible; `message` carries the backend's words.
SolverResult ClassifyPoint(const PlacementProblem& problem, const Eigen::VectorXd& theta,
                           int iterations, bool hit_limit, const std::string& message);

/// True once θ's smallest constraint reaches what the objective can still gain from: 0 for
/// kFeasibility, the margin cap for kMaxMargin (t cannot exceed it); never for
/// kClosestToPreferred. Backends stop there (the paper's first-feasible semantics).
bool NothingLeftToGain(const PlacementProblem& problem, double smallest_constraint);

/// The margin the feasibility-style backends (ceres, nlopt-direct) aim for: the problem's
/// margin_cap, or 1 mm when it is uncapped. A target above 0 leaves room for the difference
/// between the solver's field and the verifying checker's.
double TargetMargin(const PlacementProblem& problem);

/// θ clamped into the set's ranges (solvers may step a rounding error outside them).
Eigen::VectorXd ClampToRanges(const PlacementProblem& problem, const Eigen::VectorXd& theta);

/// "[a, b, c]" at full precision, for messages that can be pasted into a test.
std::string FormatTheta(const Eigen::VectorXd& theta);

}  // namespace placegrasp
