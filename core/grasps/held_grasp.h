#pragma once

#include <Eigen/Geometry>

namespace placegrasp {

/// Non-slippage (Eq. 1b): the grasp is fixed in the object, so the gripper follows the object
/// from x0 to any x_f: g_f = x_f · x0⁻¹ · g0. X_OG = x0⁻¹ · g0 is computed once per grasp.
class HeldGrasp {
 public:
  HeldGrasp(const Eigen::Isometry3d& X_WO0, const Eigen::Isometry3d& X_WG0)
      : X_OG_(X_WO0.inverse() * X_WG0) {}

  /// g_f for the object at X_WOf.
  Eigen::Isometry3d GripperAt(const Eigen::Isometry3d& X_WOf) const { return X_WOf * X_OG_; }
  /// The gripper in the object frame.
  const Eigen::Isometry3d& X_OG() const { return X_OG_; }

 private:
  Eigen::Isometry3d X_OG_;
};

/// Eq. 1b for one placement: g_f = x_f · x0⁻¹ · g0.
inline Eigen::Isometry3d GripperAtPlacement(const Eigen::Isometry3d& X_WOf,
                                            const Eigen::Isometry3d& X_WO0,
                                            const Eigen::Isometry3d& X_WG0) {
  return HeldGrasp(X_WO0, X_WG0).GripperAt(X_WOf);
}

}  // namespace placegrasp
