#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace placegrasp {

/// Tolerance on |RᵀR − I| and |det R − 1| beyond which a rotation is an input error (DESIGN §2).
inline constexpr double kRotationTolerance = 1e-6;
/// Farther from the origin [m], a position is a unit or typing error: no robot scene spans it.
inline constexpr double kMaxPosition = 1000;
/// Larger [rad], an rpy angle is in degrees by mistake (90 for a quarter turn).
inline constexpr double kMaxRpyAngle = 2 * M_PI;

/// R = Rz(yaw)·Ry(pitch)·Rx(roll): extrinsic X-Y-Z, as in scene files.
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

/// Largest deviation of R from a proper rotation: max(|RᵀR − I|∞, |det R − 1|).
double RotationError(const Eigen::Matrix3d& rotation);

/// True when every entry is finite and the rotation part is orthonormal within kRotationTolerance.
bool IsRigidTransform(const Eigen::Isometry3d& pose);

/// @throws std::invalid_argument naming `what` when the pose has NaN/inf entries, a position
/// beyond kMaxPosition, or a rotation part that is not orthonormal within kRotationTolerance.
/// Never repairs the pose.
void CheckRigidTransform(const Eigen::Isometry3d& pose, const std::string& what);

/// Rigid motion rotating by `angle` about the line through `point` along the unit `axis`.
Eigen::Isometry3d RotationAboutLine(const Eigen::Vector3d& axis, const Eigen::Vector3d& point,
                                    double angle);

/// The keys of a pose in a scene or grasp file (DESIGN §2): {xyz, rpy}, {xyz, quat_wxyz} or
/// {matrix}; xyz alone means no rotation. Readers of YAML and JSON fill this; PoseFromComponents
/// does the checking once.
struct PoseComponents {
  std::optional<std::vector<double>> xyz, rpy, quat_wxyz;
  std::optional<std::vector<std::vector<double>>> matrix;
};

/// @throws std::invalid_argument naming `what` for a wrong combination of keys, wrong lengths,
/// NaN/inf, a quaternion that is not unit within kRotationTolerance, or a matrix whose rotation
/// is not orthonormal or whose last row is not [0, 0, 0, 1]. Nothing is normalised.
Eigen::Isometry3d PoseFromComponents(const PoseComponents& pose, const std::string& what);

/// Pose as a row-major 4×4 nested array text, full precision (for error messages and logs).
std::string FormatPose(const Eigen::Isometry3d& pose);

}  // namespace placegrasp
