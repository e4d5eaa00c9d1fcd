#pragma once

#include <memory>
#include <vector>

#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

/// A field defined in frame S, placed in the world by X_WS.
class PosedSdf final : public SignedDistanceField {
 public:
  /// @throws std::invalid_argument when X_WS is not a rigid transform.
  PosedSdf(std::shared_ptr<const SignedDistanceField> field, const Eigen::Isometry3d& X_WS);
  double Distance(const Eigen::Vector3d& p_W) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p_W, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override;
  double ErrorBound(const Eigen::Vector3d& p_W) const override {
    return field_->ErrorBound(X_SW_ * p_W);
  }
  double MaxErrorBound() const override { return field_->MaxErrorBound(); }
  bool DistanceIsUpperBound() const override { return field_->DistanceIsUpperBound(); }
  double UpperBound(const Eigen::Vector3d& p_W) const override {
    return field_->UpperBound(X_SW_ * p_W);
  }

 private:
  std::shared_ptr<const SignedDistanceField> field_;
  Eigen::Isometry3d X_WS_, X_SW_;
};

/// Union of bodies: the minimum of their fields. Exact wherever the result is ≥ 0 (outside every
/// body the distance to the union is the smallest distance to a part); inside overlapping parts
/// it under-reports the depth. It is 1-Lipschitz. The gradient is the minimising part's (ties:
/// the first part).
class UnionSdf final : public SignedDistanceField {
 public:
  /// @pre at least one part.
  explicit UnionSdf(std::vector<std::shared_ptr<const SignedDistanceField>> parts);
  double Distance(const Eigen::Vector3d& p) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override { return bounds_; }
  /// The largest of the parts' bounds: min_i d_i ≤ min_i (f_i + e_i) ≤ min_i f_i + max_i e_i.
  double ErrorBound(const Eigen::Vector3d& p) const override;
  double MaxErrorBound() const override { return max_error_bound_; }
  /// The true distance to the union is at most each part's, so at most the least of their
  /// upper bounds.
  bool DistanceIsUpperBound() const override;
  double UpperBound(const Eigen::Vector3d& p) const override;
  /// Node-wise minimum of the parts' own lattice samples, so each part uses its fast path.
  void SampleLattice(const GridLattice& lattice, double band, std::vector<float>* values,
                     const ProgressCallback& progress = {}) const override;

 private:
  std::vector<std::shared_ptr<const SignedDistanceField>> parts_;
  Eigen::AlignedBox3d bounds_;
  double max_error_bound_ = 0;
};

/// Box of `box` transformed by `pose` (the axis-aligned box around its eight corners).
Eigen::AlignedBox3d TransformBox(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& pose);

}  // namespace placegrasp
