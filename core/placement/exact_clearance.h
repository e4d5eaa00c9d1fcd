#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/grasps/gripper.h"
#include "core/sdf/environment_part.h"
#include "core/sdf/mesh_sdf.h"

namespace placegrasp {

/// The exact clearance φ(O_G, O_e) between the gripper's pieces (boxes, or a mesh gripper's
/// parts, each a Body) and the environment's solids, by FCL with the GST_INDEP solver (libccd's
/// default returns wrong box–box distances).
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
  /// Whether the gripper at X_WG touches, overlaps or lies inside the environment (Distance()
  /// == 0, found without computing distances).
  bool GripperCollides(const GripperModel& gripper, double width,
                       const Eigen::Isometry3d& X_WG) const;

  /// A closed triangle mesh (an object in its frame) prepared for repeated collision queries.
  class Body {
   public:
    /// @throws std::invalid_argument naming `what` when the mesh is empty or not closed.
    Body(const TriangleMesh& mesh, const std::string& what);
    ~Body();
    /// The mesh's exact signed distance field, in its frame.
    const MeshSdf& solid() const;

   private:
    friend class ExactClearance;
    struct Impl;
    std::unique_ptr<Impl> impl_;
  };
  /// Whether the body at X_WB touches, overlaps or contains an environment part, or lies
  /// inside one: triangle against solid primitives and triangle soups, and, because a soup
  /// inside a soup meets no triangle, a body vertex inside a mesh part or a part's
  /// representative point inside the body.
  bool BodyCollides(const Body& body, const Eigen::Isometry3d& X_WB) const;
  /// The distance between the body at X_WB and the environment; 0 when BodyCollides.
  double BodyDistance(const Body& body, const Eigen::Isometry3d& X_WB) const;

 private:
  /// A mesh gripper's parts as bodies, built at the first query and kept (with the gripper).
  const std::vector<std::unique_ptr<Body>>& PartBodies(const GripperModel& gripper) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace placegrasp
