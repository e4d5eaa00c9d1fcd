#include "solvers/ceres_solver.h"

#include <ceres/ceres.h>

namespace placegrasp {
namespace {

// All hinge residuals of the problem over one parameter block θ.
class HingeResiduals final : public ceres::CostFunction {
 public:
  HingeResiduals(const PlacementProblem& problem, double target)
      : problem_(problem), target_(target) {
    set_num_residuals(problem.num_constraints());
    mutable_parameter_block_sizes()->push_back(problem.num_parameters());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = problem_.num_parameters(), m = problem_.num_constraints();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(problem_.num_variables());  // t = 0 if epigraph
    x.head(n) = Eigen::Map<const Eigen::VectorXd>(parameters[0], n);
    Eigen::VectorXd values;
    Eigen::MatrixXd jacobian;
    const bool want_jacobian = jacobians && jacobians[0];
    problem_.Constraints(x, &values, want_jacobian ? &jacobian : nullptr);
    for (int j = 0; j < m; ++j) {
      const double r = target_ - values[j];
      residuals[j] = r > 0 ? r : 0;
      if (!want_jacobian) continue;
      for (int i = 0; i < n; ++i) jacobians[0][j * n + i] = r > 0 ? -jacobian(j, i) : 0;
    }
    return values.allFinite();
  }

 private:
  const PlacementProblem& problem_;
  double target_;
};

}  // namespace

SolverResult CeresSolver::Search(const PlacementProblem& problem,
                                 const Eigen::VectorXd& start) const {
  const int n = problem.num_parameters();
  Eigen::VectorXd theta = start;
  ceres::Problem::Options problem_options;
  ceres::Problem least_squares(problem_options);  // owns the cost function
  least_squares.AddResidualBlock(new HingeResiduals(problem, TargetMargin(problem)), nullptr,
                                 theta.data());
  const Eigen::VectorXd lower = problem.placing_set().LowerBounds();
  const Eigen::VectorXd upper = problem.placing_set().UpperBounds();
  for (int i = 0; i < n; ++i) {
    least_squares.SetParameterLowerBound(theta.data(), i, lower[i]);
    least_squares.SetParameterUpperBound(theta.data(), i, upper[i]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.max_num_iterations = options_.max_iterations;
  options.max_solver_time_in_seconds = options_.max_seconds;
  options.function_tolerance = options_.tolerance;
  options.parameter_tolerance = options_.tolerance;
  options.gradient_tolerance = 1e-3 * options_.tolerance;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;  // grasps already run in parallel
  ceres::Solver::Summary summary;
  ceres::Solve(options, &least_squares, &summary);
  const bool hit_limit = summary.termination_type == ceres::NO_CONVERGENCE;
  SolverResult result = ClassifyPoint(problem, theta, static_cast<int>(summary.iterations.size()),
                                      hit_limit, "Ceres: " + summary.message);
  if (summary.termination_type == ceres::FAILURE && !result.feasible()) {
    result.status = SearchStatus::kFailed;
  }
  return result;
}

}  // namespace placegrasp
