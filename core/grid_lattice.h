#pragma once

#include <Eigen/Geometry>
#include <cstddef>

namespace placegrasp {

/// Regular lattice of nodes origin + h·(i, j, k), 0 ≤ i < dims.x() etc.; node (i, j, k) has the
/// linear index i + dims.x()·(j + dims.y()·k) (x fastest, for cache-friendly trilinear lookups).
struct GridLattice {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double voxel = 0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();

  size_t NodeCount() const {
    return static_cast<size_t>(dims.x()) * static_cast<size_t>(dims.y()) *
           static_cast<size_t>(dims.z());
  }
  size_t Index(int i, int j, int k) const {
    return static_cast<size_t>(i) +
           static_cast<size_t>(dims.x()) *
               (static_cast<size_t>(j) + static_cast<size_t>(dims.y()) * static_cast<size_t>(k));
  }
  Eigen::Vector3d Node(int i, int j, int k) const {
    return origin + voxel * Eigen::Vector3d(i, j, k);
  }
  Eigen::AlignedBox3d Box() const {
    return {origin, origin + voxel * (dims - Eigen::Vector3i::Ones()).cast<double>()};
  }
};

}  // namespace placegrasp
