#pragma once

#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

// Exact SDFs of solid primitives in their own frame (DESIGN §2: boxes centred, cylinders and
// capsules along local z, centred). Place them in the world with PosedSdf.
//
// On medial axes, where the field has no gradient, each returns the one-sided gradient named
// in its comment; every one returns a unit vector everywhere.

/// Box of full size `size`. Inside, the gradient is the normal of the nearest face (ties: lowest
/// axis index, positive side when the coordinate is 0).
class BoxSdf final : public SignedDistanceField {
 public:
  /// @throws std::invalid_argument unless every size component is positive and finite.
  explicit BoxSdf(const Eigen::Vector3d& size);
  double Distance(const Eigen::Vector3d& p) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override { return {-half_, half_}; }
  bool DistanceIsUpperBound() const override { return true; }  // exact
  const Eigen::Vector3d& half_size() const { return half_; }

 private:
  Eigen::Vector3d half_;
};

/// Sphere of `radius` about the origin; at the centre the gradient is +z.
class SphereSdf final : public SignedDistanceField {
 public:
  explicit SphereSdf(double radius);
  double Distance(const Eigen::Vector3d& p) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override;
  bool DistanceIsUpperBound() const override { return true; }  // exact

 private:
  double radius_;
};

/// Solid cylinder of `radius` and `length` along z. On the axis the radial direction is +x;
/// inside, ties between the side and a cap go to the side.
class CylinderSdf final : public SignedDistanceField {
 public:
  CylinderSdf(double radius, double length);
  double Distance(const Eigen::Vector3d& p) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override;
  bool DistanceIsUpperBound() const override { return true; }  // exact

 private:
  double radius_, half_length_;
};

/// Capsule: all points within `radius` of the segment z ∈ [−length/2, length/2]. On the segment
/// itself the gradient is +x.
class CapsuleSdf final : public SignedDistanceField {
 public:
  CapsuleSdf(double radius, double length);
  double Distance(const Eigen::Vector3d& p) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  Eigen::AlignedBox3d Bounds() const override;
  bool DistanceIsUpperBound() const override { return true; }  // exact

 private:
  double radius_, half_length_;
};

}  // namespace placegrasp
