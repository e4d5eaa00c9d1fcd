#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/filter/filter_grasps.h"
#include "core/placement/clearance.h"
#include "core/placement/placement_order.h"
#include "core/scene/scene.h"
#include "core/sdf/grid_sdf.h"

namespace placegrasp {

/// Whether the filter certifies the grasps' motions (grasp_motions.h) or only g0 and g_f.
enum class MotionMode { kChecked, kNone };
inline constexpr EnumName<MotionMode> kMotionModeNames[] = {{MotionMode::kChecked, "checked"},
                                                            {MotionMode::kNone, "none"}};
inline const char* ToString(MotionMode mode) { return NameOf(kMotionModeNames, mode); }

/// The words of an on/off switch (`--object-clearance`, Python's object_clearance=).
inline constexpr EnumName<bool> kSwitchNames[] = {{true, "on"}, {false, "off"}};

/// Overrides of a scene's settings for one filter run, whatever the placement search.
struct FilterSettings {
  ClearanceMode mode = ClearanceMode::kConservative;
  std::optional<double> d_safe;       ///< replaces the scene's
  std::optional<double> step_linear;  ///< replaces the step of every linear factor
  std::optional<double> step_angle;   ///< replaces the step of every rotation factor
  std::optional<MotionMode> motion;   ///< replaces the scene's: `none` for the two-pose check
  /// Turns the scene's object–environment clearance on or off; a margin turns it on.
  std::optional<bool> object_clearance;
  std::optional<double> object_margin;
  /// Progress bars on stderr for the grid build and the filter (drawn only on a terminal).
  bool progress = false;
  /// @throws InvalidField naming d_safe, step_linear, step_angle or object_margin.
  void Validate() const;
};

/// Everything a run decided and what it used, for the result file and the summary.
struct FilterRun {
  std::string method;  ///< the placement search that decided
  std::vector<Grasp> grasps;
  std::vector<Placement> placements;  ///< S_f sampled at `steps`
  FilterResult filter;
  ClearanceMode mode = ClearanceMode::kConservative;
  double d_safe = 0;
  double covering_radius = 0;
  std::vector<double> steps;  ///< per placing-set factor
  /// The order the discrete search walked `placements` in (the other methods do not walk them).
  PlacementOrder placement_order = PlacementOrder::kGrid;
  std::shared_ptr<const GridSdf> grid;  ///< null when no query region met the environment
  /// The environment's exact field (the grid's source).
  std::shared_ptr<const SignedDistanceField> exact_field;
  /// The clearance decision over the grid (or the exact field when there is no grid).
  std::shared_ptr<const ClearanceChecker> checker;
  /// The motion checks over the same checker; null for `motion: none`.
  std::shared_ptr<const MotionChecker> motions;
  /// The object's clearance at x_f and along the place leg over its own grid (the environment
  /// without the excepted parts); null when off. `object_at_placements` is its verdict on each
  /// of `placements`; the discrete search skips the blocked ones.
  std::shared_ptr<const ObjectClearanceChecker> object;
  std::shared_ptr<const GridSdf> object_grid;  ///< null when no placement meets the parts
  std::shared_ptr<const SignedDistanceField> object_exact_field;  ///< the object grid's source
  std::vector<ObjectClearance> object_at_placements;
  double object_seconds = 0;  ///< the object's grid and its verdicts on every placement
  double grid_seconds = 0, total_seconds = 0;  ///< grid: both grids' build
};

/// The steps used for each factor of the scene's placing set under the overrides.
std::vector<double> PlacingSteps(const PlacingSet& set, const FilterSettings& settings);

/// The box that every gripper sample of every grasp at g0 and at every g_f can reach, and with
/// `motions` along every motion too: the union of the gripper's bounding spheres at both ends of
/// each (the box is convex, so it holds the spheres between).
Eigen::AlignedBox3d GripperReach(const std::vector<Grasp>& grasps,
                                 const std::vector<Placement>& placements,
                                 const Eigen::Isometry3d& X_WO0, const GripperModel& gripper,
                                 const MotionSettings* motions = nullptr);

/// The object–environment clearance the settings ask for: the scene's, turned on or off by
/// `object_clearance`, with `object_margin` (which turns it on) replacing the margin, and
/// `except` unset resolved to the task's support parts (left unset without a task).
ObjectClearanceSettings ObjectClearanceFor(const Scene& scene, const FilterSettings& settings);

/// Conservative mode promises that a grasp it keeps clears the true environment. It cannot
/// promise that against a Poisson reconstruction: the surface is fitted smoothly between the
/// measured points and may pass inside thin or unseen geometry (on the paper's rack it smooths
/// the pegs away), so no bound on its distances holds.
/// @throws std::invalid_argument naming the part and what to do instead.
void RequireCertifiable(const std::vector<EnvironmentPart>& environment, ClearanceMode mode);

/// Everything but the search: the sampled placements, the environment field and its grid over
/// the gripper's reach (clipped to the environment's bounds plus the padding), the checker,
/// and with object clearance on, the object's checker and its verdict on every placement.
/// `run.filter` is left empty for FilterGrasps to fill.
/// @throws std::invalid_argument for invalid settings, a grid over the memory cap, an
/// `object_clearance.except` that names no part or every part, or conservative mode on an
/// environment part reconstructed by Poisson (RequireCertifiable).
FilterRun PrepareFilter(const Scene& scene, std::vector<Grasp> grasps,
                        const FilterSettings& settings);

/// FilterGrasps on the prepared run with `search`, timed into the run.
void DecideGrasps(const Scene& scene, const PlacementSearch& search, bool progress, FilterRun* run);

}  // namespace placegrasp
