#include "solvers/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

namespace placegrasp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The problem as Ipopt's TNLP, with one constraint: the soft minimum of every constraint
// (PlacementProblem::SoftMinimum). With one row per gripper sample, each iteration factorised a
// KKT system of ~5,000 rows in MUMPS, 15–90 ms before the first iteration and ~15 ms for each
// after. The value and its gradient are computed together and cached per x, since Ipopt asks
// for them separately at the same point.
class PlacementTnlp final : public Ipopt::TNLP {
 public:
  PlacementTnlp(const PlacementProblem& problem, const Eigen::VectorXd& start, double max_seconds)
      : problem_(problem),
        start_(start),
        deadline_(std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(max_seconds))) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = 1;
    nnz_jac_g = n;
    nnz_h_lag = 0;  // limited-memory quasi-Newton
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    Eigen::Map<Eigen::VectorXd>(x_l, n) = problem_.VariableLowerBounds();
    Eigen::Map<Eigen::VectorXd>(x_u, n) = problem_.VariableUpperBounds();
    for (Index j = 0; j < m; ++j) g_l[j] = 0, g_u[j] = 2e19;  // s ≥ 0 (≥ 1e19 is +∞)
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    Eigen::Map<Eigen::VectorXd>(x, n) = start_;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    obj_value = problem_.Objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    Eigen::VectorXd gradient;
    problem_.Objective(Eigen::Map<const Eigen::VectorXd>(x, n), &gradient);
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = gradient;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index, Number* g) override {
    Update(n, x, new_x);
    g[0] = soft_minimum_;
    return std::isfinite(soft_minimum_);
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {  // structure: the one row holds every variable (θ has 1 to 4 entries)
      for (Index i = 0; i < n; ++i) rows[i] = 0, cols[i] = i;
      return true;
    }
    Update(n, x, new_x);
    Eigen::Map<Eigen::VectorXd>(values, n) = gradient_;
    return gradient_.allFinite();
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (NothingLeftToGain(problem_, best_smallest_)) {
      stopped_done_ = true;
      return false;
    }
    return std::chrono::steady_clock::now() < deadline_;
  }

  bool stopped_done() const { return stopped_done_; }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_theta_ = problem_.Theta(Eigen::Map<const Eigen::VectorXd>(x, n));
  }

  const Eigen::VectorXd& final_theta() const { return final_theta_; }
  /// The evaluated θ whose smallest constraint (without t) was largest, and that value.
  const Eigen::VectorXd& best_theta() const { return best_theta_; }
  double best_smallest() const { return best_smallest_; }

 private:
  void Update(Index n, const Number* x, bool new_x) {
    if (!new_x && gradient_.size() > 0) return;
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    double smallest = 0;
    soft_minimum_ = problem_.SoftMinimum(xv, &gradient_, &smallest);
    if (problem_.epigraph()) smallest += xv[problem_.num_parameters()];
    if (smallest > best_smallest_) {
      best_smallest_ = smallest;
      best_theta_ = problem_.Theta(xv);
    }
  }

  const PlacementProblem& problem_;
  Eigen::VectorXd start_;
  std::chrono::steady_clock::time_point deadline_;
  double soft_minimum_ = 0;
  Eigen::VectorXd gradient_, final_theta_, best_theta_;
  double best_smallest_ = -std::numeric_limits<double>::infinity();
  bool stopped_done_ = false;
};

const char* Describe(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Ipopt converged";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Ipopt converged to an acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Ipopt detected a locally infeasible problem";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Ipopt reached max_iterations";
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::User_Requested_Stop:
      return "Ipopt reached max_seconds";
    case Ipopt::Restoration_Failed:
      return "Ipopt's restoration phase failed";
    default:
      return "Ipopt stopped with an error";
  }
}

std::mutex& IpoptLock() {
  static std::mutex lock;
  return lock;
}

}  // namespace

SolverResult IpoptSolver::Search(const PlacementProblem& problem,
                                 const Eigen::VectorXd& start) const {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("tol", options_.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options_.tolerance);
  app->Options()->SetIntegerValue("max_iter", options_.max_iterations);
  app->Options()->SetNumericValue("max_cpu_time", options_.max_seconds);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // θ stays inside its ranges

  const Eigen::VectorXd x0 = problem.InitialPoint(start);
  Ipopt::SmartPtr<PlacementTnlp> tnlp = new PlacementTnlp(problem, x0, options_.max_seconds);
  std::lock_guard<std::mutex> guard(IpoptLock());
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    SolverResult failed;
    failed.message = "Ipopt could not be initialised";
    return failed;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  const int iterations =
      Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  const bool hit_limit = status == Ipopt::Maximum_Iterations_Exceeded ||
                         status == Ipopt::Maximum_CpuTime_Exceeded ||
                         (status == Ipopt::User_Requested_Stop && !tnlp->stopped_done());
  Eigen::VectorXd theta = tnlp->final_theta();
  if (tnlp->stopped_done() || theta.size() == 0 ||
      (tnlp->best_smallest() >= 0 && problem.SmallestConstraint(theta) < 0)) {
    theta = tnlp->best_theta();
  }
  const char* description =
      tnlp->stopped_done() ? "Ipopt stopped: nothing left to gain" : Describe(status);
  if (theta.size() == 0) theta = start;
  SolverResult result = ClassifyPoint(problem, theta, iterations, hit_limit, description);
  if (status < 0 && !hit_limit && !result.feasible()) result.status = SearchStatus::kFailed;
  return result;
}

}  // namespace placegrasp
