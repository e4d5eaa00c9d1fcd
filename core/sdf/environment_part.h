#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/sdf/signed_distance_field.h"

namespace placegrasp {

/// One environment body: a primitive (DESIGN §2), a mesh, or a field built from sensor data,
/// placed by X_WP.
struct EnvironmentPart {
  enum class Shape { kBox, kSphere, kCylinder, kCapsule, kMesh, kField };
  Shape shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box
  double radius = 0, length = 0;                   ///< sphere, cylinder, capsule
  std::string mesh_path;                           ///< as written in the file, or how it was made
  double scale = 1.0;
  TriangleMesh mesh;  ///< mesh parts: loaded and scaled, in the part's frame; field parts: the
                      ///< surface of the field's body (export and exact checks)
  std::shared_ptr<const SignedDistanceField> field;  ///< field parts, in world
  std::vector<Eigen::Vector3d> field_pieces;         ///< field parts: a point in every piece
  bool sensed = false;  ///< built from sensor data (it has no file of its own)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  std::string name;  ///< "environment[i]" or the entry's `name:`

  /// The part as a triangle mesh in world (primitives tessellated; for export).
  TriangleMesh WorldMesh() const;
};

}  // namespace placegrasp
