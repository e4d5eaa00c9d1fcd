#pragma once

#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

/// Points on a mesh's surface with a stated covering radius: every point of every face lies
/// within `covering_radius` of some sample.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;
  double covering_radius = 0;
};

/// Rows of points on every face, parallel to its longest edge AB: rows from AB to the apex C at
/// most `spacing` apart (t ≤ spacing), each row's points from side to side at most `spacing`
/// apart (s ≤ spacing), ends included.
///
/// Covering radius. AB is the longest edge, so the angles at A and B are acute and the face
/// between two neighbouring rows is a trapezoid whose longer, lower row holds the perpendicular
/// foot of each of its points. A point p is thus within t of its foot on the lower row and the
/// foot within s/2 of a sample: |p − sample| ≤ √(t² + s²/4) ≤ spacing·√5/2. covering_radius is
/// the largest √(t² + s²/4) over the faces. Rows keep slivers (long, thin faces, as revolved
/// profiles make) to one row of points, where a subdivision into similar triangles would not.
/// @throws std::invalid_argument when spacing is not positive and finite or the mesh is empty.
SurfaceSamples SampleSurface(const TriangleMesh& mesh, double spacing);

}  // namespace placegrasp
