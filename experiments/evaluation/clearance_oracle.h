#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/grasps/grasp.h"
#include "core/placement/exact_clearance.h"
#include "experiments/fixtures/task_scenarios.h"

namespace placegrasp {

struct OracleOptions {
  /// The true placing set is the scenario's LxR set sampled at its steps / refinement (the
  /// paper's methods sample at those steps or coarser, so this is ≥ 10× finer than any).
  double refinement = 10;
  /// Largest gap between checked poses along a straight motion where it passes within this of
  /// the environment; farther away the exact distance says how far the next check may be [m].
  double motion_step = 0.002;
  double pregrasp_distance = 0.1;  ///< the pick approach along z_G into g0 [m]
  double friction = 0.5;           ///< Coulomb μ of the antipodal test
  /// @throws std::invalid_argument naming the first field out of range.
  void Validate() const;
};

/// Why a pick succeeds or not: `ok`, `penetrates`, `no_contacts`, `outside_friction_cone`
/// (core/grasps/antipodal_check.h), `collision_at_g0` or `collision_on_approach`.
struct PickTruth {
  bool ok = false;
  std::string reason;
};

/// Whether some placement of the true set achieves the task with the grasp.
struct PlaceTruth {
  bool achievable = false;
  int placement = -1;  ///< the first achieving one, in placements() order
  long checked = 0;    ///< placements looked at
};

/// The exact geometric check of clearance claims, sharing no approximation with the filter:
/// exact triangle meshes and solid primitives through FCL (GST_INDEP), no SDF, no d_safe, no
/// samples of the gripper. It says whether the geometry is free, not whether the task succeeds:
/// that is a physics trial's verdict (sim/, README "Physics trials"). The committed paper tables
/// still use it as their ground truth; their rerun on trials is the next step.
///
/// Pick: the mesh antipodal test (contacts inside the friction cone, no penetration) and the
/// gripper free of the table and environment at g0 and along its straight approach.
/// Place: some x_f of the true set where (a) the gripper at g_f = x_f·x0⁻¹·g0 is free, (b) the
/// object at x_f is free (the task's support is 1 mm away by construction, so "free" is the
/// intended contact), and (c) the last leg of the placing motion, object and gripper moving
/// together along the scenario's approach into x_f, is free.
///
/// Straight motions are checked by sphere tracing: at each pose the exact distance d to the
/// environment is computed and the next pose is max(d, motion_step) farther, so the motion is
/// certified free between poses wherever it keeps more than motion_step away.
/// Thread-safe; the object's part of (b) and (c) is computed once per placement.
class ClearanceOracle {
 public:
  /// @throws std::invalid_argument for invalid options or an object mesh that is not closed.
  ClearanceOracle(const TaskScenario& scenario, const OracleOptions& options = {});
  ~ClearanceOracle();

  PickTruth Pick(const Grasp& grasp) const;
  PlaceTruth Place(const Grasp& grasp) const;
  /// Up to `count` achieving placements of the grasp (indices into placements()), the gripper's
  /// best clearance at g_f first: the first 4·count that achieve in a walk over the placements
  /// in a stride coprime to their number (so they spread over the set), ranked by FCL's
  /// exact distance. Empty when none achieves.
  std::vector<int> AchievingPlacements(const Grasp& grasp, int count) const;
  /// For an achievable grasp: how many of `draws` in-hand errors (the object at x_f·δ, δ a
  /// translation of σ_translation per axis and a rotation vector of σ_rotation per axis in the
  /// object frame) leave the object and its last leg free at the achieving placement.
  int NoiseSuccesses(const PlaceTruth& truth, double sigma_translation, double sigma_rotation,
                     int draws, std::uint64_t seed) const;

  const std::vector<Placement>& placements() const { return placements_; }
  /// Is the object alone free at placement `index` and along its last leg into it?
  bool ObjectFits(int index) const;

 private:
  bool ObjectFitsAt(const Eigen::Isometry3d& X_WOf) const;
  // Whether the grasp, its gripper at X_WGf, achieves the task at placement `placement`:
  // gripper free there, object free there, and their last leg free.
  bool Achieves(const Grasp& grasp, const Eigen::Isometry3d& X_WGf, int placement) const;
  // The gripper's last leg into g_f (the pose itself included).
  bool GripperApproachFree(const Grasp& grasp, const Eigen::Isometry3d& X_WGf) const;

  TaskScenario scenario_;
  OracleOptions options_;
  ExactClearance environment_;
  ExactClearance::Body object_;
  GripperModel gripper_;
  std::vector<Placement> placements_;
  // Per placement: 0 not yet known, 1 the object fits, 2 it does not.
  mutable std::unique_ptr<std::atomic<signed char>[]> object_fits_;
};

}  // namespace placegrasp
