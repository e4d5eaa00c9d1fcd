#include "core/sdf/grid_sdf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace placegrasp {

std::shared_ptr<GridSdf> GridSdf::Build(std::shared_ptr<const SignedDistanceField> source,
                                        const Eigen::AlignedBox3d& region, double voxel,
                                        size_t max_bytes, double exact_band,
                                        const ProgressCallback& progress) {
  if (!(voxel > 0) || !std::isfinite(voxel)) {
    throw std::invalid_argument("sdf voxel must be a positive length in metres, got " +
                                std::to_string(voxel));
  }
  if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite()) {
    throw std::invalid_argument("the region for the SDF grid is empty or not finite");
  }
  const Eigen::Vector3d size = region.sizes();
  Eigen::Vector3d node_counts;
  for (int a = 0; a < 3; ++a) node_counts[a] = std::max(2.0, std::ceil(size[a] / voxel) + 1);
  const double bytes = node_counts.prod() * sizeof(float);
  if (bytes > static_cast<double>(max_bytes)) {
    // Grid bytes scale with voxel^-3: the voxel that fits is voxel·cbrt(bytes / cap), rounded up.
    const double fitting = std::ceil(voxel * std::cbrt(bytes / max_bytes) * 1e4 * 1.01) / 1e4;
    std::ostringstream m;
    m << "the SDF grid at voxel " << voxel << " m over a region of " << size.x() << " x "
      << size.y() << " x " << size.z() << " m needs " << bytes / 1e6 << " MB, more than the "
      << max_bytes / 1e6 << " MB cap; use `sdf: {voxel: " << fitting
      << "}` or larger, or raise the cap (sdf.max_memory_mb)";
    throw std::invalid_argument(m.str());
  }
  GridLattice lattice;
  lattice.origin = region.min();
  lattice.voxel = voxel;
  lattice.dims = node_counts.cast<int>();
  if (!(exact_band >= 0) || !std::isfinite(exact_band)) {
    throw std::invalid_argument("the exact band of an SDF grid must be ≥ 0, got " +
                                std::to_string(exact_band));
  }
  return std::shared_ptr<GridSdf>(new GridSdf(std::move(source), lattice, exact_band, progress));
}

GridSdf::GridSdf(std::shared_ptr<const SignedDistanceField> source, const GridLattice& lattice,
                 double exact_band, const ProgressCallback& progress)
    : source_(std::move(source)),
      lattice_(lattice),
      upper_(lattice.Box().max()),
      inverse_voxel_(1.0 / lattice.voxel),
      interpolation_bound_(0.5 * std::sqrt(3.0) * lattice.voxel),
      error_bound_(interpolation_bound_ + source_->MaxErrorBound()),
      exact_band_(exact_band),
      source_is_upper_bound_(source_->DistanceIsUpperBound()) {
  source_->SampleLattice(lattice_, exact_band_, &values_, progress);
}

double GridSdf::Distance(const Eigen::Vector3d& p) const {
  return Contains(p) ? Interpolate(p, nullptr) : source_->Distance(p);
}

double GridSdf::UpperBound(const Eigen::Vector3d& p) const {
  const double bound = BandUpperBound(p);
  return bound < std::numeric_limits<double>::infinity() ? bound : source_->UpperBound(p);
}

double GridSdf::BandUpperBound(const Eigen::Vector3d& p) const {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (!source_is_upper_bound_ || !Contains(p)) return kNone;
  // The cell Trilinear interpolates in.
  const Eigen::Vector3d u = (p - lattice_.origin) * inverse_voxel_;
  int i[3];
  for (int a = 0; a < 3; ++a) i[a] = std::min(static_cast<int>(u[a]), lattice_.dims[a] - 2);
  // A far block's value exceeds the band but may round down to a float step under it, so an
  // exact node is one a step inside the band.
  const double float_step = std::ldexp(exact_band_, -23);  // of any |v| ≤ band
  for (int dz = 0; dz < 2; ++dz) {
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        const float v = values_[lattice_.Index(i[0] + dx, i[1] + dy, i[2] + dz)];
        if (!(std::abs(v) < exact_band_ - float_step)) return kNone;
      }
    }
  }
  return Interpolate(p, nullptr) + interpolation_bound_ + float_step;
}

double GridSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  if (!Contains(p)) return source_->DistanceAndGradient(p, gradient);
  return Interpolate(p, gradient);
}

}  // namespace placegrasp
