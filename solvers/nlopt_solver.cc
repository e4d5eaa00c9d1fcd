#include "solvers/nlopt_solver.h"

#include <limits>
#include <nlopt.hpp>
#include <string>

#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

// What the callbacks share: the problem, and the evaluated θ with the largest smallest
// constraint (a fallback answer when the algorithm ends elsewhere).
struct Callbacks {
  explicit Callbacks(const PlacementProblem* p) : problem(p) {}
  const PlacementProblem* problem;
  nlopt::opt* opt = nullptr;  // stopped once nothing is left to gain
  bool done = false;
  int evaluations = 0;
  Eigen::VectorXd best_theta;
  double best_smallest = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd values;
  Eigen::MatrixXd jacobian;

  void Track(const Eigen::VectorXd& x, double smallest) {
    if (smallest > best_smallest) best_smallest = smallest, best_theta = problem->Theta(x);
    if (opt && !done && NothingLeftToGain(*problem, best_smallest)) {
      done = true;
      opt->force_stop();
    }
  }
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Callbacks*>(data);
  ++c->evaluations;
  Eigen::VectorXd gradient;
  const double value =
      c->problem->Objective(Eigen::Map<const Eigen::VectorXd>(x, n), grad ? &gradient : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = gradient;
  return value;
}

// NLopt wants fc(x) ≤ 0, so it gets −c(x); grad is m × n, row-major.
void Constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                 void* data) {
  auto* c = static_cast<Callbacks*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  c->problem->Constraints(xv, &c->values, grad ? &c->jacobian : nullptr);
  Eigen::Map<Eigen::VectorXd>(result, m) = -c->values;
  if (grad) {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m, n) =
        -c->jacobian;
  }
  const double t = c->problem->epigraph() ? x[c->problem->num_parameters()] : 0.0;
  c->Track(xv, c->values.size() ? c->values.minCoeff() + t : 0.0);
}

// MMA and CCSAQ solve one dual subproblem per iteration whose size grows with the number of
// constraints, so with ~2,000 gripper samples they reach any time cap; they get the soft minimum
// (PlacementProblem::SoftMinimum) as their one constraint, −s(x) ≤ 0.
double SoftMinimumConstraint(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Callbacks*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::VectorXd gradient;
  double smallest = 0;
  const double s = c->problem->SoftMinimum(xv, grad ? &gradient : nullptr, &smallest);
  const double t = c->problem->epigraph() ? x[c->problem->num_parameters()] : 0.0;
  c->Track(xv, smallest + t);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = -gradient;
  return -s;
}

// DIRECT's objective: −min_j c_j(θ), minimised.
double NegativeSmallest(unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<Callbacks*>(data);
  ++c->evaluations;
  const Eigen::Map<const Eigen::VectorXd> theta(x, n);
  const double smallest = c->problem->SmallestConstraint(theta);
  c->Track(theta, smallest);
  return -smallest;
}

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

const char* Describe(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return "NLopt converged";
    case nlopt::STOPVAL_REACHED:
      return "NLopt reached the stop value";
    case nlopt::MAXEVAL_REACHED:
      return "NLopt reached max_iterations evaluations";
    case nlopt::MAXTIME_REACHED:
      return "NLopt reached max_seconds";
    default:
      return "NLopt stopped";
  }
}

nlopt::algorithm ToNlopt(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::kSlsqp:
      return nlopt::LD_SLSQP;
    case NloptAlgorithm::kMma:
      return nlopt::LD_MMA;
    case NloptAlgorithm::kCcsaq:
      return nlopt::LD_CCSAQ;
    case NloptAlgorithm::kCobyla:
      return nlopt::LN_COBYLA;
    case NloptAlgorithm::kAuglag:
      return nlopt::AUGLAG;
    case NloptAlgorithm::kDirect:
      return nlopt::GN_DIRECT_L;
  }
  return nlopt::LD_SLSQP;
}

}  // namespace

NloptSolver::NloptSolver(NloptAlgorithm algorithm, std::string name, SolverOptions options)
    : algorithm_(algorithm), name_(std::move(name)), options_(std::move(options)) {}

bool NloptSolver::thread_safe() const {
  if (algorithm_ != NloptAlgorithm::kDirect) return true;
  const auto refiner = MakeLocalRefiner(options_, name());
  return !refiner || refiner->thread_safe();
}

SolverResult NloptSolver::Search(const PlacementProblem& problem,
                                 const Eigen::VectorXd& start) const {
  return algorithm_ == NloptAlgorithm::kDirect ? Direct(problem, start) : Local(problem, start);
}

SolverResult NloptSolver::Local(const PlacementProblem& problem,
                                const Eigen::VectorXd& start) const {
  const int n = problem.num_variables();
  Eigen::VectorXd x0 = problem.InitialPoint(start);
  Eigen::VectorXd lower = problem.VariableLowerBounds(), upper = problem.VariableUpperBounds();
  Eigen::VectorXd step = 0.1 * (upper - lower);
  if (problem.epigraph()) {
    // t's lower bound is −∞; a finite one a metre below the start keeps COBYLA's and MMA's
    // initial steps sensible without excluding any point a solver would visit.
    const int t = problem.num_parameters();
    lower[t] = x0[t] - 1.0;
    step[t] = 0.01;
  }
  nlopt::opt opt(ToNlopt(algorithm_), n);
  if (algorithm_ == NloptAlgorithm::kAuglag) {
    nlopt::opt local(nlopt::LD_LBFGS, n);
    local.set_xtol_rel(options_.tolerance);
    local.set_maxeval(options_.max_iterations);
    opt.set_local_optimizer(local);
  }
  Callbacks callbacks(&problem);
  callbacks.opt = &opt;
  opt.set_lower_bounds(ToStd(lower));
  opt.set_upper_bounds(ToStd(upper));
  opt.set_initial_step(ToStd(step));
  opt.set_min_objective(Objective, &callbacks);
  const double constraint_tolerance = 0.1 * options_.tolerance;
  if (algorithm_ == NloptAlgorithm::kMma || algorithm_ == NloptAlgorithm::kCcsaq) {
    opt.add_inequality_constraint(SoftMinimumConstraint, &callbacks, constraint_tolerance);
  } else {
    opt.add_inequality_mconstraint(
        Constraints, &callbacks,
        std::vector<double>(problem.num_constraints(), constraint_tolerance));
  }
  opt.set_xtol_rel(options_.tolerance);
  // A constant objective would meet any ftol at once, before a feasible point is reached.
  if (problem.options().objective != PlacementObjective::kFeasibility) {
    opt.set_ftol_rel(options_.tolerance);
  }
  opt.set_maxeval(options_.max_iterations);
  opt.set_maxtime(options_.max_seconds);
  std::vector<double> x = ToStd(x0);
  double f = 0;
  nlopt::result r = nlopt::FAILURE;
  std::string message;
  try {
    r = opt.optimize(x, f);
    message = Describe(r);
  } catch (const nlopt::forced_stop&) {
    message = "NLopt stopped: nothing left to gain";
  } catch (const nlopt::roundoff_limited&) {
    message = "NLopt stopped by round-off";
  } catch (const std::exception& e) {
    message = std::string("NLopt failed: ") + e.what();
  }
  Eigen::VectorXd theta = problem.Theta(Eigen::Map<const Eigen::VectorXd>(x.data(), n));
  if (callbacks.done || (callbacks.best_smallest >= 0 && problem.SmallestConstraint(theta) < 0)) {
    theta = callbacks.best_theta;
  }
  return ClassifyPoint(problem, theta, callbacks.evaluations,
                       r == nlopt::MAXEVAL_REACHED || r == nlopt::MAXTIME_REACHED, message);
}

SolverResult NloptSolver::Direct(const PlacementProblem& problem,
                                 const Eigen::VectorXd& start) const {
  const int n = problem.num_parameters();
  nlopt::opt opt(nlopt::GN_DIRECT_L, n);
  Callbacks callbacks(&problem);
  opt.set_lower_bounds(ToStd(problem.placing_set().LowerBounds()));
  opt.set_upper_bounds(ToStd(problem.placing_set().UpperBounds()));
  opt.set_min_objective(NegativeSmallest, &callbacks);
  opt.set_stopval(-TargetMargin(problem));  // stop once some θ clears by the target
  opt.set_maxeval(options_.max_iterations);
  opt.set_maxtime(options_.max_seconds);
  std::vector<double> x = ToStd(start);
  double f = 0;
  std::string message;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(x, f);
    message = std::string("DIRECT-L: ") + Describe(r);
  } catch (const std::exception& e) {
    message = std::string("DIRECT-L failed: ") + e.what();
  }
  Eigen::VectorXd theta = callbacks.best_theta.size() ? callbacks.best_theta : start;
  SolverResult result =
      ClassifyPoint(problem, theta, callbacks.evaluations,
                    r == nlopt::MAXEVAL_REACHED || r == nlopt::MAXTIME_REACHED, message);
  if (result.feasible()) return result;
  // Polish DIRECT's best point with the local refiner.
  const auto refiner = MakeLocalRefiner(options_, name());
  if (!refiner) return result;
  const SolverResult polished = refiner->Solve(problem, theta);
  SolverResult out = polished;
  out.iterations += result.iterations;
  out.message = result.message + "; then " + options_.local + ": " + polished.message;
  return out;
}

}  // namespace placegrasp
