#include "core/sensing/tsdf_volume.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace placegrasp {
namespace {

// Two floats (value and weight) per voxel.
constexpr double kBytesPerVoxel = 2 * sizeof(float);

Eigen::Vector3i VoxelCounts(const TsdfOptions& o) {
  Eigen::Vector3i dims;
  for (int a = 0; a < 3; ++a) {
    dims[a] = static_cast<int>(std::max(1.0, std::ceil(o.region.sizes()[a] / o.voxel)));
  }
  return dims;
}

}  // namespace

void TsdfOptions::Validate() const {
  if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite()) {
    throw std::invalid_argument("sensing.region is empty or not finite; give min < max");
  }
  if (!(voxel > 0) || !std::isfinite(voxel)) {
    throw std::invalid_argument("sensing.voxel must be a positive length in metres");
  }
  if (!(truncation >= 0) || !std::isfinite(truncation)) {
    throw std::invalid_argument("sensing.truncation must be ≥ 0 metres (0: three voxels)");
  }
  const Eigen::Vector3d counts = (region.sizes() / voxel).array().ceil().max(1.0);
  const double mb = counts.prod() * kBytesPerVoxel / 1e6;
  if (mb > max_memory_mb) {
    std::ostringstream m;
    m << "the TSDF volume at voxel " << voxel << " m over sensing.region needs " << mb
      << " MB, more than the " << max_memory_mb << " MB cap; use sensing.voxel "
      << std::ceil(voxel * std::cbrt(mb / max_memory_mb) * 1.01e4) / 1e4
      << " or larger, or a smaller region";
    throw std::invalid_argument(m.str());
  }
}

TsdfVolume::TsdfVolume(const TsdfOptions& options) {
  options.Validate();
  lattice_.voxel = options.voxel;
  lattice_.dims = VoxelCounts(options);
  lattice_.origin = options.region.min() + Eigen::Vector3d::Constant(0.5 * options.voxel);
  truncation_ = options.EffectiveTruncation();
  tsdf_.assign(lattice_.NodeCount(), 0.0f);
  weight_.assign(lattice_.NodeCount(), 0.0f);
}

void TsdfVolume::Integrate(const DepthImage& image) {
  const CameraIntrinsics& K = image.intrinsics;
  K.Validate("depth image intrinsics");
  if (image.depth.size() != static_cast<size_t>(K.width) * K.height) {
    throw std::invalid_argument("the depth image does not have width x height pixels");
  }
  const Eigen::Isometry3d X_CW = image.X_WC.inverse();
  tbb::parallel_for(0, lattice_.dims.z(), [&](int k) {
    for (int j = 0; j < lattice_.dims.y(); ++j) {
      for (int i = 0; i < lattice_.dims.x(); ++i) {
        const Eigen::Vector3d p_C = X_CW * lattice_.Node(i, j, k);
        if (!(p_C.z() > 0)) continue;
        const int u = static_cast<int>(std::lround(K.fx * p_C.x() / p_C.z() + K.cx));
        const int v = static_cast<int>(std::lround(K.fy * p_C.y() / p_C.z() + K.cy));
        if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
        const double depth = image.Depth(u, v);
        if (!(depth > 0)) continue;
        // Along the ray, the distance scales with |p_C| / z.
        const double sdf = (depth - p_C.z()) * p_C.norm() / p_C.z();
        if (sdf < -truncation_) continue;
        const size_t n = lattice_.Index(i, j, k);
        const float w = weight_[n];
        tsdf_[n] = static_cast<float>((tsdf_[n] * w + std::min(sdf, truncation_)) / (w + 1));
        weight_[n] = w + 1;
      }
    }
  });
}

std::vector<std::uint8_t> TsdfVolume::Occupancy(bool unobserved_occupied) const {
  std::vector<std::uint8_t> occupied(tsdf_.size());
  for (size_t n = 0; n < tsdf_.size(); ++n) {
    occupied[n] = weight_[n] > 0 ? (tsdf_[n] < 0) : unobserved_occupied;
  }
  return occupied;
}

}  // namespace placegrasp
