#include "core/sdf/cubic_grid_sdf.h"

#include <algorithm>
#include <cmath>

namespace placegrasp {
namespace {

// Catmull-Rom weights of nodes −1, 0, 1, 2 at t ∈ [0, 1] and their derivatives in t.
void CatmullRom(double t, double w[4], double dw[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2 * t2 - t);
  w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
  dw[0] = 0.5 * (-3 * t2 + 4 * t - 1);
  dw[1] = 0.5 * (9 * t2 - 10 * t);
  dw[2] = 0.5 * (-9 * t2 + 8 * t + 1);
  dw[3] = 0.5 * (3 * t2 - 2 * t);
}

// The stencil may reach up to this far from p: two nodes along each axis.
constexpr double kStencilReachFactor = 2 * 1.7320508075688772;  // 2·√3
// Extra overestimate beyond the exact band: negative weights (≤ 0.477) times the slack of the
// Lipschitz lower bounds (≤ 2 · 3.5·√3·h, signed_distance_field.cc's 8-node blocks).
constexpr double kBandSlackFactor = 0.477 * 2 * 3.5 * 1.7320508075688772;

}  // namespace

CubicGridSdf::CubicGridSdf(std::shared_ptr<const GridSdf> grid) : grid_(std::move(grid)) {}

double CubicGridSdf::Interpolate(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const GridLattice& lattice = grid_->lattice();
  const std::vector<float>& values = grid_->values();
  const Eigen::Vector3d u = (p - lattice.origin) / lattice.voxel;
  double w[3][4], dw[3][4];
  int index[3][4];
  for (int a = 0; a < 3; ++a) {
    const int i = std::min(static_cast<int>(u[a]), lattice.dims[a] - 2);
    CatmullRom(u[a] - i, w[a], dw[a]);
    for (int k = 0; k < 4; ++k) index[a][k] = std::clamp(i - 1 + k, 0, lattice.dims[a] - 1);
  }
  double value = 0;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int c = 0; c < 4; ++c) {
    for (int b = 0; b < 4; ++b) {
      const float* row = values.data() + lattice.Index(0, index[1][b], index[2][c]);
      double s = 0, ds = 0;
      for (int a = 0; a < 4; ++a) {
        const double v = row[index[0][a]];
        s += w[0][a] * v;
        ds += dw[0][a] * v;
      }
      value += w[1][b] * w[2][c] * s;
      g.x() += w[1][b] * w[2][c] * ds;
      g.y() += dw[1][b] * w[2][c] * s;
      g.z() += w[1][b] * dw[2][c] * s;
    }
  }
  if (gradient) *gradient = g / lattice.voxel;
  return value;
}

double CubicGridSdf::Distance(const Eigen::Vector3d& p) const {
  return grid_->Contains(p) ? Interpolate(p, nullptr) : grid_->source().Distance(p);
}

double CubicGridSdf::DistanceAndGradient(const Eigen::Vector3d& p,
                                         Eigen::Vector3d* gradient) const {
  if (!grid_->Contains(p)) return grid_->source().DistanceAndGradient(p, gradient);
  return Interpolate(p, gradient);
}

double CubicGridSdf::ErrorBound(const Eigen::Vector3d& p) const {
  if (!grid_->Contains(p)) return grid_->source().ErrorBound(p);
  const double h = grid_->lattice().voxel;
  // Every stencil node lies within 2·√3·h of p, and the trilinear value is within (√3/2)·h
  // of the field, so this test proves all 64 nodes are within the exact band.
  const bool stencil_exact =
      std::abs(grid_->Distance(p)) + grid_->InterpolationErrorBound() + kStencilReachFactor * h <=
      grid_->exact_band();
  return (kCubicErrorFactor + (stencil_exact ? 0.0 : kBandSlackFactor)) * h +
         grid_->source().MaxErrorBound();
}

}  // namespace placegrasp
