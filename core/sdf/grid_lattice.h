#pragma once

#include <Eigen/Geometry>
#include <algorithm>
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

/// Trilinear interpolation of node `values` (lattice.Index order) at p, with the exact gradient
/// of the interpolant when `gradient` is given. `inverse_voxel` is 1 / lattice.voxel.
/// @pre p lies in lattice.Box() and every dimension has at least 2 nodes.
inline double Trilinear(const GridLattice& lattice, const float* values, double inverse_voxel,
                        const Eigen::Vector3d& p, Eigen::Vector3d* gradient) {
  const Eigen::Vector3d u = (p - lattice.origin) * inverse_voxel;
  int i[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    i[a] = std::min(static_cast<int>(u[a]), lattice.dims[a] - 2);
    t[a] = u[a] - i[a];
  }
  const size_t sx = 1, sy = lattice.dims.x(), sz = sy * lattice.dims.y();
  const float* c = values + lattice.Index(i[0], i[1], i[2]);
  const double c000 = c[0], c100 = c[sx], c010 = c[sy], c110 = c[sx + sy];
  const double c001 = c[sz], c101 = c[sx + sz], c011 = c[sy + sz], c111 = c[sx + sy + sz];
  const double c00 = c000 + t[0] * (c100 - c000), c10 = c010 + t[0] * (c110 - c010);
  const double c01 = c001 + t[0] * (c101 - c001), c11 = c011 + t[0] * (c111 - c011);
  const double c0 = c00 + t[1] * (c10 - c00), c1 = c01 + t[1] * (c11 - c01);
  if (gradient) {
    const double dx0 = (c100 - c000) + t[1] * ((c110 - c010) - (c100 - c000));
    const double dx1 = (c101 - c001) + t[1] * ((c111 - c011) - (c101 - c001));
    const double dy = (c10 - c00) + t[2] * ((c11 - c01) - (c10 - c00));
    *gradient = Eigen::Vector3d(dx0 + t[2] * (dx1 - dx0), dy, c1 - c0);
    *gradient *= inverse_voxel;
  }
  return c0 + t[2] * (c1 - c0);
}

}  // namespace placegrasp
