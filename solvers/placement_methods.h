#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/filter/filter_run.h"
#include "core/placement/placement_order.h"
#include "core/placement/placement_search.h"
#include "solvers/placement_solver.h"

namespace placegrasp {

// The registry: the only place that maps method names to placement searches (DESIGN §4).

/// The field a continuous solver's constraints read: the C1 cubic interpolant of the run's grid
/// (default), the trilinear grid itself (gradients jump at cell faces), or the exact
/// environment field (slow for meshes). Without a grid, all three are the exact field. The
/// object's constraints (object clearance) read the same kind over the object's grid.
enum class SolverField { kCubic, kTrilinear, kExact };
inline constexpr EnumName<SolverField> kSolverFieldNames[] = {
    {SolverField::kCubic, "cubic"},
    {SolverField::kTrilinear, "trilinear"},
    {SolverField::kExact, "exact"}};
inline const char* ToString(SolverField field) { return NameOf(kSolverFieldNames, field); }
std::shared_ptr<const SignedDistanceField> SolverFieldFor(const FilterRun& run, SolverField field);

/// The paper's search, the default method.
inline constexpr const char* kDiscreteMethod = "discrete";

/// Branch and bound over θ (core/placement/branch_and_bound.h): it certifies infeasibility.
inline constexpr const char* kBranchAndBoundMethod = "bnb";

/// How a method searches S_f: by sampling it (the paper's discrete search), by branch and
/// bound over θ in a parametrised set, certifying what it rejects, or over θ by a continuous
/// backend or the hybrid.
enum class MethodKind { kSampling, kCertified, kContinuous };

/// Every method name, in the order comparisons list them: discrete, bnb, ipopt, nlopt-slsqp,
/// nlopt-mma, nlopt-ccsaq, nlopt-cobyla, nlopt-auglag, nlopt-direct, ceres, hybrid. Methods
/// whose library was not built are listed too and are not available.
std::vector<std::string> PlacementMethodNames();
/// "discrete | ipopt | ..." for help texts.
std::string PlacementMethodList(const std::string& separator);

/// @throws std::invalid_argument "unknown method 'M'; the methods are: ..." for another name.
MethodKind KindOf(const std::string& method);
/// Empty when `method` was built, else what to install.
/// @throws std::invalid_argument for an unknown name.
std::string UnavailableReason(const std::string& method);

/// Everything a method is configured by besides the grasp and the run.
struct MethodSettings {
  SolverOptions solver;
  PlacementProblemOptions problem;
  SolverField field = SolverField::kCubic;
  /// Discrete search: check every placement (and count the feasible ones) instead of stopping
  /// at the first; the witness is then the placement with the largest clearance.
  bool all_placements = false;
  /// Discrete search: the order it walks the placements in, which decides its witness (with
  /// all_placements the witness is the largest clearance whatever the order).
  PlacementOrder placement_order = PlacementOrder::kGrid;
  /// @throws InvalidField naming the field that is wrong, `local` included (it must name a
  /// continuous method), and all_placements or a placement order other than grid with a
  /// `method` that is not the discrete search.
  void Validate(const std::string& method) const;
  /// Settings are shared by a run's methods and each reads what applies to it; a setting away
  /// from its default that none of `methods` reads is refused rather than ignored. The readers:
  /// `starts` the hybrid; `local` the hybrid and nlopt-direct; `discrete_steps` the discrete
  /// search, bnb and the hybrid; `objective` and `preferred` the continuous methods but Ceres; every other
  /// solver and problem setting, and `field`, the continuous methods.
  /// @throws InvalidField naming the setting, e.g. starts: "applies to the hybrid method only".
  /// Call it after Validate(method) for each method, which names an unknown one.
  void RequireRead(const std::vector<std::string>& methods) const;
};

/// The search `method` stands for on the prepared run: the discrete search over the run's
/// placements (or over the set sampled at solver.discrete_steps) in settings.placement_order;
/// branch and bound down to the
/// run's steps (or solver.discrete_steps), rejecting cells by the run's grid (its exact field
/// without one), with the run's object check; or a continuous backend over the run's placing
/// set whose constraints read SolverFieldFor(run, settings.field); the hybrid seeds at twice
/// the run's steps unless solver.discrete_steps says otherwise.
/// @throws std::invalid_argument for an unknown method, invalid settings, or a method other
/// than the discrete search on a list of poses.
std::unique_ptr<PlacementSearch> MakePlacementSearch(const std::string& method, const Scene& scene,
                                                     const FilterRun& run,
                                                     const MethodSettings& settings);

/// A continuous backend over one grasp's PlacementProblem (for the hybrid's and DIRECT's
/// local refiner, and tests).
/// @throws std::invalid_argument for a name that is not a continuous method.
std::unique_ptr<PlacementSolver> MakePlacementSolver(const std::string& method,
                                                     const SolverOptions& options = {});

/// The local refiner `options.local` names for `caller` (the hybrid or nlopt-direct), or null
/// when it names none or the caller itself.
/// @throws InvalidField("local", ...) when it names the hybrid or a method that is not
/// continuous.
std::unique_ptr<PlacementSolver> MakeLocalRefiner(const SolverOptions& options,
                                                  const std::string& caller);

}  // namespace placegrasp
