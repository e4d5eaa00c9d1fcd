#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/geometry/triangle_mesh.h"
#include "core/grasps/gripper.h"
#include "core/sdf/mesh_sdf.h"

namespace placegrasp {

/// The surface the object stands on at x0: the plane through `point` with upward unit `normal`
/// (world frame).
struct SupportPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// The horizontal plane (normal +z_W) through the lowest point of the object at X_WO0: objects
/// rest upright on a table in world.
SupportPlane SupportUnder(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_WO0);

/// True when the gripper at X_WG (opening `width`) or on its straight pre-grasp approach, the
/// pieces swept back along −z_G by `approach_distance`, reaches below the support plane: a grasp
/// from under the table. Exact: a swept piece is within the hull of its two end positions, and a
/// hull lies above a plane exactly when its corners (a box's) or vertices (a mesh's) do.
bool ReachesBelowSupport(const GripperModel& gripper, const Eigen::Isometry3d& X_WG, double width,
                         const SupportPlane& support, double approach_distance);

/// True when some point of the gripper's boxes at X_OG lies deeper than `tolerance` inside the
/// object: each face is split until its patches are no larger than `spacing`, and a patch is
/// dismissed at once when its centre's distance exceeds its half-diagonal (the SDF is
/// 1-Lipschitz), so a pose is decided with few queries. A mesh gripper's parts are checked at
/// their surface samples (the gripper model's spacing, not `spacing`).
bool GripperPenetrates(const MeshSdf& object_O, const GripperModel& gripper,
                       const Eigen::Isometry3d& X_OG, double width, double spacing,
                       double tolerance);

struct AntipodalCheckOptions {
  double friction = 0.5;                ///< Coulomb μ: the cone's half-angle is atan(μ)
  double penetration_tolerance = 1e-4;  ///< pads may touch the surface, not enter it [m]
  double sample_spacing = 0.002;        ///< pad ray grid, and the penetration resolution
  /// @throws std::invalid_argument naming the first field out of range.
  void Validate() const;
};

/// The outcome of CheckAntipodal. `reason` is `ok`, `penetrates`, `no_contacts` (nothing
/// between the fingers at any pad height) or `outside_friction_cone`.
struct AntipodalCheckResult {
  bool ok = false;
  std::string reason;
  double alignment = -1;  ///< min(n₊·y_G, −n₋·y_G) at the two contacts
  Eigen::Vector3d contact_plus_O = Eigen::Vector3d::Zero();   ///< where the +y pad touches
  Eigen::Vector3d contact_minus_O = Eigen::Vector3d::Zero();  ///< where the −y pad touches
};

/// The 3D antipodal test of a grasp on the object's exact mesh, independent of how the grasp
/// was found: the gripper does not penetrate the object, and each flat finger pad, closing along
/// y_G, first touches the object (the nearest hit of rays cast inward from a grid over the pad,
/// sample_spacing apart) where the object's outward normal lies within the friction cone of the
/// closing axis. `no_contacts` when either pad would close on nothing.
AntipodalCheckResult CheckAntipodal(const MeshSdf& object_O, const GripperModel& gripper,
                                    const Eigen::Isometry3d& X_OG, double width,
                                    const AntipodalCheckOptions& options);

}  // namespace placegrasp
