#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sdf/grid_lattice.h"
#include "core/sensing/depth_camera.h"

namespace placegrasp {

/// Settings of a TSDF volume over a region of interest.
struct TsdfOptions {
  Eigen::AlignedBox3d region;   ///< world box fused; nothing is known outside it
  double voxel = 0.004;         ///< voxel side [m]
  double truncation = 0;        ///< truncation distance [m]; 0 means 3 voxels
  double max_memory_mb = 2048;  ///< refuse volumes larger than this
  /// @throws std::invalid_argument naming the field: an empty or non-finite region, a
  /// non-positive voxel, a negative truncation, or a volume over max_memory_mb (with a voxel that
  /// fits).
  void Validate() const;
  double EffectiveTruncation() const { return truncation > 0 ? truncation : 3 * voxel; }
};

/// Truncated signed distance fusion of posed depth images (Curless and Levoy; KinectFusion's
/// projective update). Each voxel centre is projected into every image; where the pixel has a
/// depth, the distance along the ray from the voxel to the measured surface, clamped to
/// ±truncation, joins the voxel's running average (weight 1 per view). Voxels farther than the
/// truncation behind the surface are not updated (they are occluded), and pixels without depth
/// update nothing: the volume never guesses.
class TsdfVolume {
 public:
  /// @throws std::invalid_argument as TsdfOptions::Validate.
  explicit TsdfVolume(const TsdfOptions& options);

  /// Fuses one image (in parallel over voxel slices).
  /// @throws std::invalid_argument for bad intrinsics or a depth buffer of the wrong size.
  void Integrate(const DepthImage& image);

  /// Voxel centres are the lattice's nodes.
  const GridLattice& lattice() const { return lattice_; }
  double truncation() const { return truncation_; }
  /// Fused signed distance [m] (positive in front of the surface) and its weight (views).
  float tsdf(size_t i) const { return tsdf_[i]; }
  float weight(size_t i) const { return weight_[i]; }

  /// 1 where a voxel is taken as occupied: observed behind the surface (fused value < 0), or
  /// never observed when `unobserved_occupied` (the conservative default of the ESDF); else 0.
  std::vector<std::uint8_t> Occupancy(bool unobserved_occupied) const;

 private:
  GridLattice lattice_;
  double truncation_;
  std::vector<float> tsdf_, weight_;
};

}  // namespace placegrasp
