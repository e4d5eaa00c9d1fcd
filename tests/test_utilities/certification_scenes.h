#pragma once

#include <string>
#include <vector>

#include "core/geometry/mesh_io.h"
#include "core/placement/clearance.h"
#include "core/placement/exact_clearance.h"
#include "core/scene/scene.h"
#include "core/sdf/environment.h"
#include "core/sdf/grid_sdf.h"

namespace placegrasp::test {

/// The certification tests' region: the non-table parts' bounds grown by 6 cm.
inline Eigen::AlignedBox3d AroundRack(const std::vector<EnvironmentPart>& parts) {
  Eigen::AlignedBox3d box;
  for (const auto& p : parts) {
    if (p.name != "table") box.extend(p.WorldMesh().Bounds());
  }
  box.min().array() -= 0.06;
  box.max().array() += 0.06;
  return box;
}

/// The shared NDF rack mesh (`data` the shared data folder) as the one environment part.
inline EnvironmentPart NdfRackPart(const std::string& data) {
  EnvironmentPart rack;
  rack.name = "rack";
  rack.shape = EnvironmentPart::Shape::kMesh;
  rack.mesh = LoadMesh(data + "/meshes/ndf_robot/simple_rack.obj");
  rack.mesh_path = "simple_rack.obj";
  return rack;
}

/// What the certification tests check against: a gripper (by default the Panda preset's boxes;
/// 4 mm samples), the conservative checker on a 2 mm grid over `focus` grown by `margin`, and
/// FCL's exact clearance of the same parts.
struct CertificationScene {
  CertificationScene(const std::vector<EnvironmentPart>& parts, const Eigen::AlignedBox3d& focus,
                     double margin, double d_safe,
                     const GripperGeometry& geometry = GripperGeometry::FromPreset("franka_panda"))
      : gripper(geometry, 0.004),
        environment(parts),
        checker(GridSdf::Build(
                    environment.field(),
                    Eigen::AlignedBox3d(focus.min().array() - margin, focus.max().array() + margin),
                    0.002),
                environment.representative_points(), gripper, ClearanceMode::kConservative, d_safe),
        exact(parts) {}
  GripperModel gripper;
  Environment environment;
  ClearanceChecker checker;
  ExactClearance exact;
};

}  // namespace placegrasp::test
