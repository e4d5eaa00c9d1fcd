#pragma once

#include <memory>
#include <vector>

#include "core/sdf/environment_part.h"
#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

/// The environment O_e as one exact signed distance field (the union of its parts: analytic
/// primitives and CGAL mesh fields), with what the clearance check needs besides it.
class Environment {
 public:
  /// @throws std::invalid_argument when there is no part or a mesh part is unusable.
  explicit Environment(std::vector<EnvironmentPart> parts);

  std::shared_ptr<const SignedDistanceField> field() const { return field_; }
  const std::vector<EnvironmentPart>& parts() const { return parts_; }

  /// One point in every connected piece of every part (a primitive's centre; one vertex per
  /// vertex-connected component of a mesh). If no piece reaches the gripper's surface, a piece
  /// inside the gripper must contain its point, so testing these points against the gripper's
  /// own SDF rules out parts hidden inside a gripper box (DESIGN §3, third trap).
  const std::vector<Eigen::Vector3d>& representative_points() const { return representatives_; }

  Eigen::AlignedBox3d Bounds() const { return field_->Bounds(); }

 private:
  std::vector<EnvironmentPart> parts_;
  std::shared_ptr<const SignedDistanceField> field_;
  std::vector<Eigen::Vector3d> representatives_;
};

/// One point in every connected piece of the part, in world (see representative_points()).
std::vector<Eigen::Vector3d> RepresentativePoints(const EnvironmentPart& part);

/// The part's exact field in world.
std::shared_ptr<const SignedDistanceField> PartField(const EnvironmentPart& part);

}  // namespace placegrasp
