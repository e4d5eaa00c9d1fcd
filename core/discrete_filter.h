#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/clearance.h"
#include "core/grasp.h"
#include "core/placing_set.h"
#include "core/progress_bar.h"

namespace placegrasp {

/// Why a grasp was kept or rejected (the result file's `reason`).
enum class GraspVerdict { kOk, kPickCollision, kNoFeasiblePlacement };
const char* ToString(GraspVerdict verdict);

/// A placement that makes a grasp task-feasible: θ (empty for pose lists), x_f, g_f and the
/// clearance estimate at g_f. placement_index is −1 when a continuous solver found θ.
struct Witness {
  int placement_index = 0;
  Eigen::VectorXd theta;
  Eigen::Isometry3d X_WOf, X_WGf;
  double place_clearance = 0;
};

struct GraspDecision {
  GraspVerdict verdict = GraspVerdict::kPickCollision;
  double pick_clearance = 0;
  std::optional<Witness> witness;
  long placements_checked = 0;
  long feasible_placements = -1;  ///< counted only with all_placements
  long sdf_queries = 0;
  /// Set when a continuous solver decided: its status (solvers/placement_solver.h) and
  /// iterations; placements_checked then counts its iterations.
  std::string solver_status;
  int iterations = 0;
  bool feasible() const { return verdict == GraspVerdict::kOk; }
};

struct DiscreteFilterOptions {
  /// Check every placement (and count the feasible ones) instead of stopping at the first.
  /// The witness is then the placement with the largest clearance.
  bool all_placements = false;
  ProgressBar* progress = nullptr;  ///< advanced once per grasp decided
};

struct DiscreteFilterResult {
  std::vector<GraspDecision> decisions;  ///< one per grasp, in input order
  int selected = -1;                     ///< index of the max-quality feasible grasp, or −1
  double seconds = 0;
};

/// The paper's method (Eq. 1a–1e, discrete search): for each grasp, the pick clearance (1c);
/// then the placements in order until one clears (1d) — exists semantics — or all of them with
/// all_placements. Selects the max-quality feasible grasp (1a); ties go to the lower index.
/// Runs in parallel over grasps.
DiscreteFilterResult RunDiscreteFilter(const std::vector<Grasp>& grasps,
                                       const std::vector<Placement>& placements,
                                       const Eigen::Isometry3d& X_WO0,
                                       const ClearanceChecker& checker,
                                       const DiscreteFilterOptions& options = {});

}  // namespace placegrasp
