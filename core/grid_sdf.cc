#include "core/grid_sdf.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace placegrasp {

std::shared_ptr<GridSdf> GridSdf::Build(std::shared_ptr<const SignedDistanceField> source,
                                        const Eigen::AlignedBox3d& region, double voxel,
                                        size_t max_bytes, double exact_band) {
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
  return std::shared_ptr<GridSdf>(new GridSdf(std::move(source), lattice, exact_band));
}

GridSdf::GridSdf(std::shared_ptr<const SignedDistanceField> source, const GridLattice& lattice,
                 double exact_band)
    : source_(std::move(source)),
      lattice_(lattice),
      upper_(lattice.Box().max()),
      inverse_voxel_(1.0 / lattice.voxel),
      error_bound_(0.5 * std::sqrt(3.0) * lattice.voxel),
      exact_band_(exact_band) {
  source_->SampleLattice(lattice_, exact_band_, &values_);
}

bool GridSdf::Contains(const Eigen::Vector3d& p) const {
  return (p.array() >= lattice_.origin.array()).all() && (p.array() <= upper_.array()).all();
}

double GridSdf::Interpolate(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const Eigen::Vector3d u = (p - lattice_.origin) * inverse_voxel_;
  int i[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    i[a] = std::min(static_cast<int>(u[a]), lattice_.dims[a] - 2);
    t[a] = u[a] - i[a];
  }
  const size_t sx = 1, sy = lattice_.dims.x(), sz = sy * lattice_.dims.y();
  const float* c = values_.data() + lattice_.Index(i[0], i[1], i[2]);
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
    *gradient *= inverse_voxel_;
  }
  return c0 + t[2] * (c1 - c0);
}

double GridSdf::Distance(const Eigen::Vector3d& p) const {
  return Contains(p) ? Interpolate(p, nullptr) : source_->Distance(p);
}

double GridSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  if (!Contains(p)) return source_->DistanceAndGradient(p, gradient);
  return Interpolate(p, gradient);
}

}  // namespace placegrasp
