#pragma once

#include <memory>
#include <optional>

#include "core/geometry/triangle_mesh.h"
#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

/// Exact signed distance to a triangle mesh (world frame), by a CGAL AABB tree.
///
/// Sign: the angle-weighted pseudonormal of the closest feature (face, edge or vertex;
/// Bærentzen & Aanæs 2005): the point is outside when (p − c)·n ≥ 0. We use it rather than ray
/// parity or winding numbers because (1) it is provably right on closed, consistently oriented
/// meshes, (2) on the shared real meshes that are *not* closed the defects are cracks, T-junctions
/// and open visual shells, where a ray-parity vote flips whole regions but the pseudonormal stays
/// right wherever the nearest surface is oriented, and (3) it costs nothing beyond the closest-
/// point query, so a voxel grid needs one AABB query per node. A closed mesh whose faces point
/// inward (negative volume) is rejected rather than flipped.
///
/// Gradient: (p − c)/|p − c| times the sign; on the surface itself the unit pseudonormal.
class MeshSdf final : public SignedDistanceField {
 public:
  /// @throws std::invalid_argument naming `what` when the mesh is empty or closed but inverted.
  MeshSdf(const TriangleMesh& mesh_W, const std::string& what);
  ~MeshSdf() override;

  double Distance(const Eigen::Vector3d& p) const override;
  double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const override;
  /// On a closed, consistently oriented mesh the pseudonormal sign is provably right, so the
  /// distance is exact; on any other it may be wrong.
  bool DistanceIsUpperBound() const override;
  Eigen::AlignedBox3d Bounds() const override;

  /// Unsigned distance and the closest surface point.
  double UnsignedDistance(const Eigen::Vector3d& p, Eigen::Vector3d* closest = nullptr) const;

  struct RayHit {
    double distance;  ///< along the (unit) direction
    Eigen::Vector3d point;
    int face;
    Eigen::Vector3d normal;  ///< the face's unit normal
  };
  /// First surface hit of the ray origin + t·direction, t ∈ (0, max_distance], ignoring
  /// `skip_face` (the face the ray starts on), or nothing.
  std::optional<RayHit> FirstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                 double max_distance, int skip_face = -1) const;

  /// Inside test by majority vote of ray-crossing parity along three fixed skew directions.
  /// Slower and only meaningful for closed meshes; tests use it to check the pseudonormal sign.
  bool IsInsideByRayParity(const Eigen::Vector3d& p) const;

  /// The welded mesh the distances refer to.
  const TriangleMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace placegrasp
