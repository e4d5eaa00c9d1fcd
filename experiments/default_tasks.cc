#include "experiments/default_tasks.h"

#include <cmath>
#include <stdexcept>

#include "core/pose.h"

namespace placegrasp {
namespace {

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

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

// A frame whose z axis is `z` (unit), positioned at `origin`.
Eigen::Isometry3d FrameWithZ(const Eigen::Vector3d& z, const Eigen::Vector3d& origin) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
  pose.translation() = origin;
  return pose;
}

// The pose of a mug hanging by its handle on a peg (root, unit axis, radius) with the hole
// `along` out from the root. In the mug frame the hole runs along y and its upper inner edge is
// at x = handle arc centre + (handle_radius − tube radius); the peg's axis sits one peg radius
// (plus 1 mm) below that edge. The mug's y axis is the peg's and its x axis points up (handle on
// top), so the body hangs below the peg.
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

}  // namespace

std::vector<std::string> DefaultTaskNames() { return {"mug-hanging"}; }

Scene DefaultTask(const std::string& name) {
  if (name == "mug-hanging") return MugHangingTask();
  std::string known;
  for (const auto& n : DefaultTaskNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown task '" + name + "'; known tasks: " + known);
}

Scene MugHangingTask() {
  Scene scene;
  const MugParameters mug;
  scene.object.procedural_mug = mug;
  scene.object.kind = ObjectKind::kMug;
  scene.object.mesh_O = MugMesh(mug);
  // The mug stands on the table (top face z = 0), handle turned 60° from +x.
  scene.object.X_WO0 = Translation(0.0, -0.12, 0.0);
  scene.object.X_WO0.linear() = RotationFromRpy({0, 0, M_PI / 3});

  // Table, and the rack 0.3 m away: base plate and post; the pegs follow.
  const double post_radius = 0.012, post_height = 0.32, peg_height = 0.28;
  const double peg_radius = 0.006, peg_length = 0.13, peg_tilt = 15.0 * M_PI / 180;
  const Eigen::Vector3d rack(0.25, 0.12, 0.0);
  scene.environment = {
      Box("table", {0.9, 0.8, 0.04}, Translation(0.05, 0.0, -0.02)),
      Box("rack_base", {0.14, 0.14, 0.015}, Translation(rack.x(), rack.y(), 0.0075)),
      Cylinder("rack_post", post_radius, post_height,
               Translation(rack.x(), rack.y(), 0.015 + 0.5 * post_height)),
  };
  // two pegs tilted 15° up, 100° apart about the post; a mug already hangs on the second one
  // (its body, as a cylinder), as in the paper's rack with other mugs hanging.
  const Eigen::Vector3d peg_root = rack + Eigen::Vector3d(0, 0, peg_height);
  const auto peg_direction = [&](double yaw) {
    return Eigen::Vector3d(-std::cos(peg_tilt) * std::cos(yaw), -std::cos(peg_tilt) * std::sin(yaw),
                           std::sin(peg_tilt));
  };
  const Eigen::Vector3d peg_axis = peg_direction(0.0),
                        other_axis = peg_direction(100.0 * M_PI / 180);
  for (const auto& [name, axis] : {std::pair{"rack_peg", peg_axis}, {"rack_peg_2", other_axis}}) {
    scene.environment.push_back(Cylinder(name, peg_radius, peg_length,
                                         FrameWithZ(axis, peg_root + 0.5 * peg_length * axis)));
  }
  const double along_peg = 0.085;  // the mug's hole this far out along the peg
  const Eigen::Isometry3d nominal = HangingPose(mug, peg_root, peg_axis, peg_radius, along_peg);
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation().z() = 0.5 * mug.height;
  scene.environment.push_back(
      Cylinder("hanging_mug", mug.radius, mug.height,
               HangingPose(mug, peg_root, other_axis, peg_radius, 0.095) * body));

  PlacingFactor slide;
  slide.kind = PlacingFactor::Kind::kLinear;
  slide.axis = peg_axis;
  slide.lower = -0.03, slide.upper = 0.03, slide.step = 0.005;
  PlacingFactor swing;
  swing.kind = PlacingFactor::Kind::kRotation;
  swing.axis = peg_axis;
  swing.point = peg_root;
  swing.lower = -0.4, swing.upper = 0.4, swing.step = 0.1;
  scene.placing_set = PlacingSet::Parametrised(nominal, {slide, swing});

  scene.gripper = GripperGeometry::FromPreset("franka_panda");
  scene.d_safe = 0.005;
  scene.grasps.detector = "antipodal";
  scene.grasps.count = 200;
  scene.grasps.seed = 7;
  return scene;
}

}  // namespace placegrasp
