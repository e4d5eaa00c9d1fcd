#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/clearance.h"
#include "core/discrete_filter.h"
#include "core/environment.h"
#include "core/grid_sdf.h"
#include "core/scene.h"

namespace placegrasp {

/// Most gripper poses an --all-placements run may check (grasps × placements): at about a
/// microsecond each on 2 cores, the cap is minutes, not days.
inline constexpr double kMaxFullMapPoses = 1e8;

/// Command-line style overrides of a scene's settings for one filter run.
struct TaskFilterOptions {
  ClearanceMode mode = ClearanceMode::kConservative;
  std::optional<double> d_safe;
  std::optional<double> step_linear;  ///< replaces the step of every linear factor
  std::optional<double> step_angle;   ///< replaces the step of every rotation factor
  bool all_placements = false;
  /// Progress bars on stderr for the grid build and the filter (drawn only on a terminal).
  bool progress = false;
  /// @throws std::invalid_argument naming the option that is out of range.
  void Validate() const;
};

/// Everything a run decided and what it used, for the result file and the summary.
struct TaskFilterRun {
  std::vector<Grasp> grasps;
  std::vector<Placement> placements;
  DiscreteFilterResult filter;
  ClearanceMode mode = ClearanceMode::kConservative;
  double d_safe = 0;
  double covering_radius = 0;
  std::vector<double> steps;            ///< per placing-set factor
  std::shared_ptr<const GridSdf> grid;  ///< null when no query region met the environment
  /// The environment's exact field (the grid's source).
  std::shared_ptr<const SignedDistanceField> exact_field;
  /// The clearance decision over the grid (or the exact field when there is no grid).
  std::shared_ptr<const ClearanceChecker> checker;
  double grid_seconds = 0, total_seconds = 0;
};

/// The steps used for each factor of the scene's placing set under the overrides.
std::vector<double> PlacingSteps(const PlacingSet& set, const TaskFilterOptions& options);

/// The box that every gripper sample of every grasp at g0 and at every g_f can reach: the
/// union of the gripper's bounding spheres.
Eigen::AlignedBox3d GripperReach(const std::vector<Grasp>& grasps,
                                 const std::vector<Placement>& placements,
                                 const Eigen::Isometry3d& X_WO0, const GripperModel& gripper);

/// Everything but the filter itself: the sampled placements, the environment field and its grid
/// over the gripper's reach (clipped to the environment's bounds plus the padding), and the
/// checker. `run.filter` is left empty for a search method to fill.
/// @throws std::invalid_argument for invalid options or a grid over the memory cap.
TaskFilterRun PrepareTaskFilter(const Scene& scene, std::vector<Grasp> grasps,
                                const TaskFilterOptions& options);

/// PrepareTaskFilter, then the paper's discrete filter (Eq. 1a–1e).
/// @throws std::invalid_argument for invalid options, a grid over the memory cap, or an
/// all_placements map over kMaxFullMapPoses.
TaskFilterRun RunTaskFilter(const Scene& scene, std::vector<Grasp> grasps,
                            const TaskFilterOptions& options);

}  // namespace placegrasp
