#pragma once

#include <string>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

/// What a researcher needs to know about a mesh before trusting distances on it. Topology is
/// judged after welding vertices by position (DESIGN: loaders duplicate vertices per UV seam).
struct MeshReport {
  size_t vertices = 0;         ///< as loaded
  size_t welded_vertices = 0;  ///< distinct positions used by faces
  size_t faces = 0;
  size_t nonfinite_vertices = 0;  ///< NaN or infinite coordinates
  size_t degenerate_faces = 0;    ///< zero area (collinear or repeated vertices)
  size_t boundary_edges = 0;      ///< edges used by one face
  size_t nonmanifold_edges = 0;   ///< edges used by more than two faces
  size_t inconsistent_edges = 0;  ///< manifold edges whose two faces traverse them the same way
  size_t components = 0;          ///< connected by shared edges
  bool closed = false;            ///< no boundary edge
  double volume = 0;              ///< signed (divergence theorem); meaningful when closed
  double area = 0;
  Eigen::AlignedBox3d bounds;
  Eigen::Vector3d Extent() const { return bounds.sizes(); }
};

MeshReport AnalyseMesh(const TriangleMesh& mesh);

/// Multi-line human-readable report, as `placegrasp inspect` prints it.
std::string FormatMeshReport(const MeshReport& report);

/// @throws std::invalid_argument "WHAT is closed but its faces point inward (volume V m^3); ..."
/// when the mesh is closed, consistently oriented and of negative volume: signed distances on it
/// would have the wrong sign everywhere.
void RequireOutwardFaces(const MeshReport& report, const std::string& what);

/// Which role a mesh plays decides the sizes that are plausible in metres.
enum class MeshRole { kObject, kEnvironment, kGripper };

/// @throws std::invalid_argument naming `what` when the mesh is empty, has non-finite vertices,
/// has only degenerate faces, has an extent that looks like millimetres or centimetres for its
/// role (the sentence says which `scale:` to set), or, for an object or environment part, has
/// faces oriented against their neighbours (flipped faces) or is closed with every face
/// pointing inward: the signed distances of both would have the wrong sign.
void CheckMeshPlausible(const MeshReport& report, MeshRole role, const std::string& what);

}  // namespace placegrasp
