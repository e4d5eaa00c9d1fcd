#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/sdf/grid_lattice.h"
#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

/// The signed distance field (ESDF) of a set of occupied voxels, the body a TSDF volume reports
/// (voxblox, nvblox). Voxel v is the cube of side h centred on lattice node v.
///
/// Node values come from two exact Euclidean distance transforms (distance_transform.h): a free
/// node's value is d_occ − h/2 and an occupied node's −(d_free − h/2), with d_occ (d_free) the
/// distance to the nearest occupied (free) voxel centre. Between nodes the values are trilinear.
///
/// Error bound: every cube holds the ball of radius h/2 about its centre and lies in the ball of
/// radius (√3/2)·h, so at nodes the true distance f to the union of occupied cubes satisfies
/// value − (√3 − 1)/2·h ≤ f (free) and value ≤ f (occupied). With bound G of grid_sdf.h the
/// interpolant exceeds f by at most (√3/2)·h + (√3 − 1)/2·h = (√3 − ½)·h, which ErrorBound()
/// reports, so conservative clearance stays certified with respect to the occupied voxels.
///
/// Outside the lattice nothing is occupied: the value is the larger of the distance to the
/// occupied voxels' bounding box and the boundary value minus the distance to the lattice box
/// (both obey the same bound).
class OccupancySdf final : public SignedDistanceField {
 public:
  /// @pre occupied has lattice.NodeCount() entries and lattice has ≥ 2 nodes along each axis.
  /// @throws std::invalid_argument when no voxel is occupied (there is no body).
  OccupancySdf(const GridLattice& lattice, const std::vector<std::uint8_t>& occupied);

  double Distance(const Eigen::Vector3d& p) const override;
  /// The trilinear gradient inside the lattice; outside, the gradient of the term that is larger.
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override { return bounds_; }
  double ErrorBound(const Eigen::Vector3d&) const override { return error_bound_; }
  double MaxErrorBound() const override { return error_bound_; }

  const GridLattice& lattice() const { return lattice_; }
  size_t OccupiedCount() const { return occupied_count_; }
  /// One occupied voxel centre per face-connected component of occupied voxels.
  const std::vector<Eigen::Vector3d>& RepresentativePoints() const { return representatives_; }
  /// The closed surface of the occupied voxels: two triangles per face between an occupied voxel
  /// and a free one (or the outside), facing out.
  TriangleMesh BoundaryMesh() const;

 private:
  GridLattice lattice_;
  std::vector<std::uint8_t> occupied_;
  std::vector<float> values_;
  double inverse_voxel_, error_bound_;
  Eigen::AlignedBox3d bounds_;
  size_t occupied_count_ = 0;
  std::vector<Eigen::Vector3d> representatives_;
};

}  // namespace placegrasp
