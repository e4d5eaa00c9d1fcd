#pragma once

#include <string>
#include <vector>

#include "core/geometry/mesh_io.h"
#include "core/scene/scene.h"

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

}  // namespace placegrasp::test
