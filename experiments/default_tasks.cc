#include "experiments/default_tasks.h"

#include <cmath>
#include <stdexcept>

#include "core/pose.h"
#include "experiments/scene_building.h"

namespace placegrasp {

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
