#pragma once

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

/// The antipodal sampler's grasp quality Q ∈ [0, 1] (README "Grasp quality"), the mean of two
/// terms, so that Eq. 1a prefers grasps that hold the object firmly:
/// - alignment: how far inside the friction cone (half-angle α = atan μ) the contact normal at
///   the far contact lies, (cos θ − cos α) / (1 − cos α), θ its angle from the closing axis
///   (the near contact's normal is the axis by construction);
/// - centring: 1 − min(1, d / r), d the distance from the object's centre of mass to the grasp
///   axis through the two contacts (gravity's lever arm about that axis, which only the pads'
///   torsional friction resists) and r the object's largest distance from its centre of mass.
class AntipodalQuality {
 public:
  /// For grasps of `mesh` (any frame; contacts are given in the same frame) with friction μ.
  AntipodalQuality(const TriangleMesh& mesh, double friction);

  double Alignment(double cos_theta) const;
  double Centring(const Eigen::Vector3d& contact_a, const Eigen::Vector3d& contact_b) const;
  /// The mean of both terms.
  double operator()(double cos_theta, const Eigen::Vector3d& contact_a,
                    const Eigen::Vector3d& contact_b) const;

 private:
  Eigen::Vector3d centre_;
  double radius_ = 0, cos_cone_ = 1;
};

}  // namespace placegrasp
