#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/grasps/sample_tree.h"
#include "core/placement/clearance.h"
#include "core/placement/placing_set.h"
#include "core/placement/swept_bound.h"
#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

class MeshSdf;

/// The object–environment clearance at x_f and along the place leg (scene key
/// `object_clearance:`, DESIGN §1; off by default, as in the paper): the placed object must
/// keep `margin` from every environment part except those in `except`, the intended support it
/// rests on or hangs from.
struct ObjectClearanceSettings {
  bool check = false;
  double margin = 0;       ///< [m]; 0: the object may touch, not enter (DESIGN §1)
  double spacing = 0.002;  ///< between the object's surface samples (surface_samples.h) [m]
  /// Unset: the task's `support:` parts (none without a hanging task).
  std::optional<std::vector<std::string>> except;
  /// @throws InvalidField naming object_clearance.margin or .spacing when out of range.
  void Validate() const;
};

/// One placement's verdict. The clearances are certified lower bounds (the least certificate
/// of bound S), or the bound that refused; −∞ when an environment piece lies inside the object.
struct ObjectClearance {
  bool clear = false;
  double at_place = std::numeric_limits<double>::quiet_NaN();
  /// NaN without a place leg, or when x_f was refused and the leg not checked.
  double along_leg = std::numeric_limits<double>::quiet_NaN();
  /// Where a blocked leg was found blocked, u ∈ [0, 1] from its start (NaN otherwise).
  double leg_blocked_at = std::numeric_limits<double>::quiet_NaN();
};

/// Decides whether the object at x_f, and on its way along the place leg, clears the environment
/// (without the excepted parts) by the margin: bound C (clearance.h) with the object's surface
/// samples in place of the gripper's, and bound S (segment_clearance.h) along the leg.
///
/// (a) The samples cover the object's surface within r_o (surface_samples.h), so with f the
/// field and e its error bound, every surface point q has d*(q) ≥ f(p_j) − e(p_j) − r_o for
/// some sample p_j, and the sample tree's nodes give the same bound per node (bound H).
/// (b) Once the surface clears, an environment piece can only be inside the object if its
/// representative point is: tested with the object mesh's own signed distance at the start of
/// the leg (a surface that stays clear lets no piece in on the way).
/// Conservative mode certifies d* ≥ margin over the whole leg; nominal mode reads raw values.
class ObjectClearanceChecker {
 public:
  /// `field` is the environment without the excepted parts, `environment_points` one point per
  /// piece of those parts; `leg_W` the place leg's displacement into x_f (zero: x_f alone).
  /// @throws InvalidField for invalid settings; std::invalid_argument for an empty mesh or a leg
  /// that is not finite.
  ObjectClearanceChecker(std::shared_ptr<const SignedDistanceField> field,
                         std::vector<Eigen::Vector3d> environment_points,
                         const TriangleMesh& mesh_O, const ObjectClearanceSettings& settings,
                         ClearanceMode mode, const Eigen::Vector3d& leg_W,
                         double resolution = 0.001);
  ~ObjectClearanceChecker();

  /// The object at x_f and along the leg into it.
  ObjectClearance Check(const Eigen::Isometry3d& X_WOf) const;
  /// Check for every placement, in parallel; the result is in the placements' order.
  std::vector<ObjectClearance> CheckAll(const std::vector<Placement>& placements) const;

  /// How many of `verdicts` are blocked.
  static long CountBlocked(const std::vector<ObjectClearance>& verdicts);

  const ObjectClearanceSettings& settings() const { return settings_; }
  /// The object's surface samples in frame O and their covering radius r_o.
  const std::vector<Eigen::Vector3d>& samples_O() const { return tree_.samples(); }
  double sample_covering_radius() const { return sample_covering_radius_; }
  /// r_o in conservative mode, 0 in nominal mode (what the bounds subtract).
  double covering_radius() const { return covering_radius_; }
  const SignedDistanceField& field() const { return *field_; }
  ClearanceMode mode() const { return mode_; }

  /// Bound S's body (swept_bound.h): the tree, the margin and the bounds at pose X_WO.
  const SampleTree& tree() const { return tree_; }
  double threshold() const { return settings_.margin; }
  double NodeBound(const SampleTree::Node& node, const Eigen::Isometry3d& X_WO) const;
  double SampleBound(const Eigen::Vector3d& p_O, const Eigen::Isometry3d& X_WO) const;

 private:
  double SampleValue(const Eigen::Vector3d& p_W) const;
  bool EnvironmentInside(const Eigen::Isometry3d& X_WO) const;
  SegmentClearance Sweep(const StraightMotion& motion) const;

  std::shared_ptr<const SignedDistanceField> field_;
  std::vector<Eigen::Vector3d> environment_points_;
  std::unique_ptr<MeshSdf> solid_O_;  // the object's own field, for part (b)
  ObjectClearanceSettings settings_;
  ClearanceMode mode_;
  Eigen::Vector3d leg_W_;
  double resolution_;
  SampleTree tree_;
  double sample_covering_radius_ = 0, covering_radius_ = 0;
};

}  // namespace placegrasp
