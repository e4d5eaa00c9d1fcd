#pragma once

#include "solvers/placement_solver.h"

namespace placegrasp {

/// Ipopt (interior point, MUMPS, limited-memory BFGS Hessian) on the problem as a TNLP: m
/// per-point constraints with their sparse Jacobian (each row: the θ entries, and t for the
/// epigraph). Any evaluated point that met every constraint is kept as a fallback answer, so an
/// interior-point run that wanders off at the end still reports what it found, and the run
/// stops as soon as a point leaves nothing to gain (NothingLeftToGain).
///
/// Ipopt's MUMPS is not thread-safe, so solves are serialised by a process-wide lock; run
/// grasps in parallel with the other backends.
class IpoptSolver final : public PlacementSolver {
 public:
  explicit IpoptSolver(SolverOptions options) : options_(std::move(options)) {}
  std::string name() const override { return "ipopt"; }
  bool thread_safe() const override { return false; }

 protected:
  SolverResult Search(const PlacementProblem& problem, const Eigen::VectorXd& start) const override;

 private:
  SolverOptions options_;
};

}  // namespace placegrasp
