#pragma once

#include <memory>

#include "core/sdf/grid_sdf.h"

namespace placegrasp {

/// Worst-case |cubic(p) − f(p)| / h for a 1-Lipschitz f with exact node values: the maximum
/// over the cell of Σ |w_k|·|n_k − p| / h for the 64 tensor Catmull-Rom weights (2.1401 found
/// by sampling the cell at 41³ points, rounded up; cubic_grid_sdf_test checks it on fields).
inline constexpr double kCubicErrorFactor = 2.15;

/// A C1 interpolant of a GridSdf's node values: tensor-product Catmull-Rom cubics over the 4³
/// nodes around the cell, so values and gradients are continuous across cell faces (trilinear
/// gradients jump there, which stalls gradient-based solvers). It shares the grid's values.
///
/// Error. Catmull-Rom reproduces quadratics, so on smooth surfaces the error is O(h³); the
/// weights are not all positive, so for a merely 1-Lipschitz field (edges, corners) the bound
/// is kCubicErrorFactor·h, larger than trilinear's (√3/2)·h, and it does not inherit bound G's
/// direction: a cubic value can exceed the field. Beyond the grid's exact band the node values
/// are lower bounds (grid_sdf.h) whose slack the negative weights (at most 0.477 in sum) can
/// turn into an overestimate of up to 0.477 · 2 · (block half-diagonal 3.5·√3·h) ≈ 5.8·h more.
/// ErrorBound() returns these bounds; use this field for solver values and gradients and
/// certify with the trilinear grid or the exact field (DESIGN §3).
///
/// Near the grid faces the stencil repeats the edge nodes (C1 inside, continuous up to the
/// faces); outside the grid the exact source answers, as for GridSdf.
class CubicGridSdf final : public SignedDistanceField {
 public:
  explicit CubicGridSdf(std::shared_ptr<const GridSdf> grid);

  double Distance(const Eigen::Vector3d& p) const override;
  /// The exact gradient of the cubic interpolant (matches finite differences), or the
  /// source's outside the grid.
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override { return grid_->Bounds(); }
  /// kCubicErrorFactor·h where every stencil node is exact, plus the band slack elsewhere in
  /// the grid; the source's bound outside it.
  double ErrorBound(const Eigen::Vector3d& p) const override;

  const GridSdf& grid() const { return *grid_; }

 private:
  double Interpolate(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const;

  std::shared_ptr<const GridSdf> grid_;
};

}  // namespace placegrasp
