#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/grasps/grasp.h"
#include "core/grasps/gripper.h"

namespace placegrasp {

struct AntipodalOptions {
  int count = 200;
  std::uint64_t seed = 0;
  double friction = 0.5;         ///< Coulomb μ: contact normals within atan(μ) of the axis
  int approach_angles = 24;      ///< approach directions tried about each grasp axis
  double min_width = 0.002;      ///< thinner contact pairs are scan noise
  double finger_margin = 0.003;  ///< opening beyond the contact width, each side
  /// Reject grasps whose gripper, at the grasp or on its pre-grasp approach (approach_distance
  /// back along −z_G), reaches below the support the object stands on (SupportUnder).
  bool reject_below_support = true;
  double approach_distance = 0.05;
  /// @throws std::invalid_argument naming the first field out of range.
  void Validate() const;
};

/// Seeded antipodal grasps on an object mesh (frame O), returned in world at X_WO0:
/// a surface point p (area-weighted), the opposite contact q where the inward normal ray leaves
/// the object, width |p − q| + 2·finger_margin within the opening, q's normal within the
/// friction cone, approach directions about the axis p→q, a random grasp depth (contacts between
/// the TCP and 80% of the way to the fingertips); kept when the whole gripper passes
/// CheckAntipodal (no penetration, both pads first touch within the friction cone) and does not
/// reach under the support (AntipodalOptions::reject_below_support). Quality is AntipodalQuality:
/// q's friction-cone alignment and the grasp axis's distance from the centre of mass. The same
/// seed gives the same grasps. Returns fewer
/// than `count` when the object offers fewer (attempts are capped).
std::vector<Grasp> SampleAntipodalGrasps(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_WO0,
                                         const GripperGeometry& gripper,
                                         const AntipodalOptions& options);

}  // namespace placegrasp
