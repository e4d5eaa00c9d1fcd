#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/discrete_filter.h"
#include "core/grasp.h"
#include "core/task_filter.h"
#include "solvers/placement_solver.h"

namespace placegrasp {

/// One grasp decided by a PlacementSolver: the pick clearance (Eq. 1c) by the checker, then,
/// when it clears, the solver's search for x_f (Eq. 1d, 1e) on a PlacementProblem over `field`.
/// The decision's witness is the solver's verified θ (placement_index −1), solver_status and
/// iterations are filled, placements_checked counts iterations and sdf_queries every query.
struct SolvedGrasp {
  GraspDecision decision;
  SolverResult result;  ///< status kFailed with "pick collision" when the search did not run
  bool searched = false;
};

/// Every grasp decided by `solver`, in parallel over grasps (one after another for a solver
/// that is not thread_safe()), with the max-quality feasible one
/// selected (Eq. 1a) as in RunDiscreteFilter. `solved` (optional) receives the raw results;
/// `progress` (optional) is advanced once per grasp.
/// @throws std::invalid_argument when the placing set is not parametrised or the solver is not
/// available (the message says what to install).
DiscreteFilterResult RunSolverFilter(
    const std::vector<Grasp>& grasps, const PlacingSet& set, const Eigen::Isometry3d& X_WO0,
    const ClearanceChecker& checker, std::shared_ptr<const SignedDistanceField> field,
    const PlacementSolver& solver, const PlacementProblemOptions& problem_options = {},
    std::vector<SolvedGrasp>* solved = nullptr, ProgressBar* progress = nullptr);

/// The field a solver's constraints read: the C1 cubic interpolant of the run's grid (default),
/// the trilinear grid itself (gradients jump at cell faces), or the exact environment field
/// (slow for meshes). Without a grid, all three are the exact field.
enum class SolverField { kCubic, kTrilinear, kExact };
const char* ToString(SolverField field);
/// @throws std::invalid_argument for a name other than cubic, trilinear, exact.
SolverField SolverFieldFromString(const std::string& name);
std::shared_ptr<const SignedDistanceField> SolverFieldFor(const TaskFilterRun& run,
                                                          SolverField field);

/// `options` as `method` should see them in a run at `steps` (one per factor): the discrete
/// search samples at those steps and the hybrid seeds at twice them, unless discrete_steps
/// was given.
SolverOptions OptionsForRun(const std::string& method, SolverOptions options,
                            const std::vector<double>& steps);

/// How `placegrasp filter` searches S_f: the method's name (discrete, or any continuous solver
/// of solvers/solver_registry.h) and the continuous solvers' settings.
struct FilterMethod {
  std::string name = "discrete";
  SolverOptions solver;
  PlacementProblemOptions problem;
  SolverField field = SolverField::kCubic;
};

/// The whole filter of `placegrasp filter`: the core discrete filter for "discrete" (pose lists
/// and all_placements too), else PrepareTaskFilter and RunSolverFilter with the named solver.
/// Everything the method needs is checked before the grid is built.
/// @throws std::invalid_argument for an unknown or unavailable method, options out of range,
/// all_placements with a continuous method, or a grid over the memory cap.
TaskFilterRun RunFilterMethod(const Scene& scene, std::vector<Grasp> grasps,
                              const TaskFilterOptions& options, const FilterMethod& method);

}  // namespace placegrasp
