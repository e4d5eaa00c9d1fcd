#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "test_utilities/test_data.h"

namespace placegrasp::test {

inline Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

inline EnvironmentPart BoxPart(const std::string& name, const Eigen::Vector3d& size,
                               const Eigen::Isometry3d& pose) {
  EnvironmentPart part;
  part.name = name, part.shape = EnvironmentPart::Shape::kBox, part.size = size, part.X_WP = pose;
  return part;
}

/// The same parts as triangle meshes (primitives tessellated), for mesh-to-mesh comparisons.
inline std::vector<EnvironmentPart> AsMeshParts(const std::vector<EnvironmentPart>& parts) {
  std::vector<EnvironmentPart> meshes;
  for (const EnvironmentPart& part : parts) {
    EnvironmentPart mesh;
    mesh.name = part.name + "_mesh";
    mesh.shape = EnvironmentPart::Shape::kMesh;
    mesh.mesh = part.WorldMesh();
    mesh.mesh_path = "(tessellated " + part.name + ")";
    meshes.push_back(mesh);
  }
  return meshes;
}

/// A uniformly random rotation (Shoemake) and a position uniform in `box`.
inline Eigen::Isometry3d RandomPose(std::mt19937& rng, const Eigen::AlignedBox3d& box) {
  std::uniform_real_distribution<double> u(0, 1);
  const double a = u(rng), b = 2 * M_PI * u(rng), c = 2 * M_PI * u(rng);
  const Eigen::Quaterniond q(std::sqrt(a) * std::cos(c), std::sqrt(1 - a) * std::sin(b),
                             std::sqrt(1 - a) * std::cos(b), std::sqrt(a) * std::sin(c));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() =
      box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  return pose;
}

/// The real-mesh config (experiments/configs/ycb_mug_ndf_rack.yaml, the YCB mug on the NDF rack)
/// with its mesh paths pointed at `data`, the shared data folder; written into `dir` and loaded.
inline Scene LoadRealMeshConfig(const std::string& data, const TemporaryDirectory& dir) {
  return LoadScene(RealMeshConfigFile(data, dir));
}

}  // namespace placegrasp::test
