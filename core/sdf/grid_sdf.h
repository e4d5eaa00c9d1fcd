#pragma once

#include <memory>
#include <vector>

#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

/// Default cap on one grid's memory (float values): large enough for a 2 mm grid over a
/// 1 m × 1 m × 0.5 m region, far below the 24 GB machine so a mistake refuses instead of swapping.
inline constexpr size_t kDefaultGridMaxBytes = size_t{2} << 30;

/// Default width of the band around the surface where grid values are exact (metres): wider
/// than any clearance threshold d_safe + r_c + error the filter compares against.
inline constexpr double kDefaultExactBand = 0.05;

/// A voxel grid of a source field's values (stored as floats rounded toward −∞), trilinearly
/// interpolated.
///
/// Error bound (DESIGN §3): trilinear interpolation is a convex combination Σ w_k v_k of the
/// cell's corner values, and the source is 1-Lipschitz, so v_k ≤ f(n_k) ≤ f(p) + |n_k − p| and
/// Σ w_k v_k ≤ f(p) + Σ w_k |n_k − p|. The weighted corner distance is largest at the cell
/// centre, where it is (√3/2)·h (tests check this by sampling), hence
///     f(p) ≥ interpolated(p) − (√3/2)·h.                                           (bound G)
/// The bound needs only that node values do not exceed the field (v_k ≤ f(n_k)), which
/// SampleLattice guarantees: exact values within `band` of the surface, Lipschitz lower bounds
/// beyond, floats rounded down. Beyond the band, values are lower bounds and their gradients
/// are not the field's.
///
/// Queries outside the grid are answered by the exact source (never extrapolated), and the
/// bound there is 0. Build() refuses grids over the memory cap instead of allocating them.
class GridSdf final : public SignedDistanceField {
 public:
  /// Samples `source` on the lattice covering `region` at spacing `voxel` (in parallel).
  /// @throws std::invalid_argument when voxel is not positive and finite, the region is empty
  /// or non-finite, or the grid would need more than `max_bytes`; that sentence names the bytes
  /// needed and a voxel size that fits.
  static std::shared_ptr<GridSdf> Build(std::shared_ptr<const SignedDistanceField> source,
                                        const Eigen::AlignedBox3d& region, double voxel,
                                        size_t max_bytes = kDefaultGridMaxBytes,
                                        double exact_band = kDefaultExactBand,
                                        const ProgressCallback& progress = {});

  double Distance(const Eigen::Vector3d& p) const override;
  /// The exact gradient of the trilinear interpolant (cell-wise, not normalised, so it matches
  /// finite differences), or the source's outside the grid.
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override { return source_->Bounds(); }

  /// True when p is inside the lattice box (queries there are interpolated).
  bool Contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lattice_.origin.array()).all() && (p.array() <= upper_.array()).all();
  }
  /// The worst-case interpolation error (√3/2)·h of bound G.
  double InterpolationErrorBound() const { return interpolation_bound_; }
  /// (√3/2)·h plus the source's MaxErrorBound() where p is inside the grid (node values are
  /// sampled from a source that may itself exceed the true distance by that much), the source's
  /// bound where the source answers.
  double ErrorBound(const Eigen::Vector3d& p) const override {
    return Contains(p) ? error_bound_ : source_->ErrorBound(p);
  }
  double MaxErrorBound() const override { return error_bound_; }
  /// Bound G the other way. Node values within the exact band are the source's (rounded down
  /// by at most a float's step) and a node value v with |v| < band − a float step is never a far
  /// block's lower bound (those exceed the band before rounding; SampleLattice). When the source's
  /// values never fall below the truth, f(p) ≤ Σ w_k (f(n_k) + |n_k − p|) ≤ interpolated(p) +
  /// (√3/2)·h + ε wherever all eight corners are in the band. Elsewhere, and outside the grid, the
  /// source's UpperBound.
  double UpperBound(const Eigen::Vector3d& p) const override;
  /// The same bound where the grid alone gives it (all eight corners in the band, over a source
  /// whose values never fall below the truth), +∞ elsewhere: never a query of the source.
  double BandUpperBound(const Eigen::Vector3d& p) const;
  double LowerBound(const Eigen::Vector3d& p) const override {
    return Contains(p) ? Interpolate(p, nullptr) - error_bound_ : source_->LowerBound(p);
  }
  const GridLattice& lattice() const { return lattice_; }
  const SignedDistanceField& source() const { return *source_; }
  double exact_band() const { return exact_band_; }
  size_t MemoryBytes() const { return values_.size() * sizeof(float); }
  /// Node values in lattice().Index order (lower bounds of the source, see bound G).
  const std::vector<float>& values() const { return values_; }

 private:
  GridSdf(std::shared_ptr<const SignedDistanceField> source, const GridLattice& lattice,
          double exact_band, const ProgressCallback& progress);
  double Interpolate(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
    return Trilinear(lattice_, values_.data(), inverse_voxel_, p, gradient);
  }

  std::shared_ptr<const SignedDistanceField> source_;
  GridLattice lattice_;
  Eigen::Vector3d upper_;  // last node
  double inverse_voxel_, interpolation_bound_, error_bound_, exact_band_;
  bool source_is_upper_bound_;  // asked once: the source's answer is a chain of virtual calls
  std::vector<float> values_;
};

}  // namespace placegrasp
