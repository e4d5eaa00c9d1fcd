#include "solvers/solver_filter.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <stdexcept>

#include "core/cubic_grid_sdf.h"
#include "solvers/solver_registry.h"

namespace placegrasp {
namespace {

SolvedGrasp DecideGrasp(const Grasp& grasp, const PlacingSet& set, const Eigen::Isometry3d& X_WO0,
                        const ClearanceChecker& checker,
                        const std::shared_ptr<const SignedDistanceField>& field,
                        const PlacementSolver& solver, const PlacementProblemOptions& options) {
  SolvedGrasp out;
  GraspDecision& decision = out.decision;
  const PreparedGripper gripper = checker.Prepare(grasp.width);
  decision.pick_clearance = checker.Clearance(gripper, grasp.X_WG, &decision.sdf_queries);
  if (decision.pick_clearance < checker.d_safe()) {
    decision.verdict = GraspVerdict::kPickCollision;
    out.result.message = "pick collision: the search did not run";
    return out;
  }
  out.searched = true;
  const PlacementProblem problem(set, X_WO0, grasp.X_WG, checker, gripper, field, options);
  out.result = solver.Solve(problem);
  const SolverResult& r = out.result;
  decision.solver_status = ToString(r.status);
  decision.iterations = r.iterations;
  decision.placements_checked = r.iterations;
  decision.sdf_queries += r.sdf_evaluations;
  decision.verdict = r.feasible() ? GraspVerdict::kOk : GraspVerdict::kNoFeasiblePlacement;
  if (r.feasible()) {
    decision.witness = Witness{-1, r.theta, problem.ObjectPose(r.theta),
                               problem.GripperPose(r.theta), r.clearance};
  }
  return out;
}

}  // namespace

DiscreteFilterResult RunSolverFilter(const std::vector<Grasp>& grasps, const PlacingSet& set,
                                     const Eigen::Isometry3d& X_WO0,
                                     const ClearanceChecker& checker,
                                     std::shared_ptr<const SignedDistanceField> field,
                                     const PlacementSolver& solver,
                                     const PlacementProblemOptions& problem_options,
                                     std::vector<SolvedGrasp>* solved, ProgressBar* progress) {
  if (!solver.available()) throw std::invalid_argument(solver.unavailable_reason());
  if (!set.parametrised()) {
    throw std::invalid_argument("method '" + solver.name() +
                                "' needs a parametrised placing set (factors with ranges); this "
                                "scene's is a list of poses: use --method discrete");
  }
  problem_options.Validate(set.dimension());
  const auto start = std::chrono::steady_clock::now();
  std::vector<SolvedGrasp> results(grasps.size());
  const auto decide = [&](size_t i) {
    results[i] = DecideGrasp(grasps[i], set, X_WO0, checker, field, solver, problem_options);
    if (progress) progress->Advance();
  };
  if (solver.thread_safe()) {
    tbb::parallel_for(size_t{0}, grasps.size(), decide);
  } else {
    for (size_t i = 0; i < grasps.size(); ++i) decide(i);
  }
  DiscreteFilterResult filter;
  for (size_t i = 0; i < grasps.size(); ++i) {
    filter.decisions.push_back(results[i].decision);
    if (results[i].decision.feasible() &&
        (filter.selected < 0 || grasps[i].quality > grasps[filter.selected].quality)) {
      filter.selected = static_cast<int>(i);
    }
  }
  filter.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (solved) *solved = std::move(results);
  return filter;
}

const char* ToString(SolverField field) {
  switch (field) {
    case SolverField::kCubic:
      return "cubic";
    case SolverField::kTrilinear:
      return "trilinear";
    case SolverField::kExact:
      return "exact";
  }
  return "?";
}

SolverField SolverFieldFromString(const std::string& name) {
  for (auto f : {SolverField::kCubic, SolverField::kTrilinear, SolverField::kExact}) {
    if (name == ToString(f)) return f;
  }
  throw std::invalid_argument("unknown --solver-field '" + name +
                              "'; use cubic, trilinear or exact");
}

std::shared_ptr<const SignedDistanceField> SolverFieldFor(const TaskFilterRun& run,
                                                          SolverField field) {
  if (!run.grid || field == SolverField::kExact) return run.exact_field;
  if (field == SolverField::kTrilinear) return run.grid;
  return std::make_shared<CubicGridSdf>(run.grid);
}

SolverOptions OptionsForRun(const std::string& method, SolverOptions options,
                            const std::vector<double>& steps) {
  if (!options.discrete_steps.empty()) return options;
  if (method == "discrete") options.discrete_steps = steps;
  if (method == "hybrid") {
    for (double s : steps) options.discrete_steps.push_back(2 * s);
  }
  return options;
}

TaskFilterRun RunFilterMethod(const Scene& scene, std::vector<Grasp> grasps,
                              const TaskFilterOptions& options, const FilterMethod& method) {
  options.Validate();
  method.solver.Validate();
  const auto solver = MakePlacementSolver(method.name, method.solver);
  if (!solver->available()) throw std::invalid_argument(solver->unavailable_reason());
  if (method.name == "discrete") return RunTaskFilter(scene, std::move(grasps), options);
  if (options.all_placements) {
    throw std::invalid_argument("--all-placements applies to --method discrete only");
  }
  TaskFilterRun run = PrepareTaskFilter(scene, std::move(grasps), options);
  const auto run_solver =
      MakePlacementSolver(method.name, OptionsForRun(method.name, method.solver, run.steps));
  ProgressBar bar("filter (grasps)", static_cast<long>(run.grasps.size()), options.progress);
  run.filter = RunSolverFilter(run.grasps, scene.placing_set, scene.object.X_WO0, *run.checker,
                               SolverFieldFor(run, method.field), *run_solver, method.problem,
                               nullptr, &bar);
  run.total_seconds += run.filter.seconds;
  return run;
}

}  // namespace placegrasp
