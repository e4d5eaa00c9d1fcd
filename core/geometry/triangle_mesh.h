#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace placegrasp {

/// An indexed triangle mesh in metres. Colours are optional (empty, or one per vertex, in [0,1])
/// and only used for export.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::Vector3f> colors;

  bool empty() const { return faces.empty(); }
  Eigen::AlignedBox3d Bounds() const;
  double Area() const;
  /// The centre of mass at uniform density (divergence theorem over the faces); the area
  /// centroid when the enclosed volume is zero (an open or flat mesh).
  Eigen::Vector3d CentreOfMass() const;
  Eigen::Vector3d FaceNormal(int face) const;  ///< unit; zero for a degenerate face
  double FaceArea(int face) const;

  /// Appends `other`'s vertices and faces (colours kept only when both meshes have them, or
  /// when this mesh is empty).
  void Append(const TriangleMesh& other);
  TriangleMesh Transformed(const Eigen::Isometry3d& pose) const;
  TriangleMesh Scaled(double scale) const;
  void Paint(const Eigen::Vector3f& color);
};

/// Merges vertices with identical positions (exact comparison: the shared meshes repeat vertices
/// per UV seam with bit-identical coordinates) and drops faces that become degenerate by index.
TriangleMesh WeldVertices(const TriangleMesh& mesh);

}  // namespace placegrasp
