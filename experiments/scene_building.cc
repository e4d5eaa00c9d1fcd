#include "experiments/scene_building.h"

namespace placegrasp {

EnvironmentPart Box(const std::string& name, const Eigen::Vector3d& size,
                    const Eigen::Isometry3d& pose) {
  EnvironmentPart part;
  part.name = name, part.shape = EnvironmentPart::Shape::kBox, part.size = size, part.X_WP = pose;
  return part;
}

EnvironmentPart Cylinder(const std::string& name, double radius, double length,
                         const Eigen::Isometry3d& pose) {
  EnvironmentPart part;
  part.name = name, part.shape = EnvironmentPart::Shape::kCylinder;
  part.radius = radius, part.length = length, part.X_WP = pose;
  return part;
}

Eigen::Isometry3d Translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = t;
  return pose;
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  return Translation(Eigen::Vector3d(x, y, z));
}

Eigen::Isometry3d FrameWithZ(const Eigen::Vector3d& z, const Eigen::Vector3d& origin) {
  Eigen::Isometry3d pose = Translation(origin);
  pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
  return pose;
}

Eigen::Isometry3d YawAt(double yaw, const Eigen::Vector3d& origin) {
  Eigen::Isometry3d pose = Translation(origin);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

// In the mug frame the hole runs along y and its upper inner edge is at x = handle arc centre +
// (handle_radius − tube radius); the peg's axis sits one peg radius (plus 1 mm) below that edge.
Eigen::Isometry3d HangingPose(const MugParameters& mug, const Eigen::Vector3d& root,
                              const Eigen::Vector3d& axis, double peg_radius, double along) {
  const double hole_top_x =
      mug.radius - 0.5 * mug.wall + mug.handle_radius - 0.5 * mug.handle_thickness;
  const Eigen::Vector3d peg_in_mug(hole_top_x - peg_radius - 0.001, 0.0, mug.handle_height);
  const Eigen::Vector3d x_axis =
      (Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(axis) * axis).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << x_axis, axis, x_axis.cross(axis);
  pose.translation() = root + along * axis - pose.linear() * peg_in_mug;
  return pose;
}

}  // namespace placegrasp
