#pragma once

#include <memory>
#include <vector>

#include "core/gripper.h"
#include "core/scene.h"

namespace placegrasp {

/// The exact clearance φ(O_G, O_e) between the gripper's boxes and the environment's solids,
/// by FCL with the GST_INDEP solver (libccd's default returns wrong box–box distances).
/// Primitives are FCL primitives (exact, solid); meshes are OBBRSS BVH triangle soups, which
/// FCL treats as surfaces, so a gripper box wholly inside a mesh solid is found separately by
/// the mesh's inside test. This shares no approximation with the SDF filter: it is the yardstick
/// for conservative mode and the ground truth of the experiments.
class ExactClearance {
 public:
  explicit ExactClearance(const std::vector<EnvironmentPart>& parts);
  ~ExactClearance();

  /// The distance between the gripper at X_WG (opening `width`) and the environment; 0 when
  /// they touch, overlap or one contains the other.
  double Distance(const GripperModel& gripper, double width, const Eigen::Isometry3d& X_WG) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace placegrasp
