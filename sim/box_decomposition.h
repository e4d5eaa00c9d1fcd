#pragma once

#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

/// MuJoCo collides convex shapes only, so a concave mesh (a mug with its handle, a rack, a shelf,
/// a socket) enters the physics as convex pieces. Ours are boxes built from the mesh's own signed
/// distance (the exact MeshSdf): a grid of cells of side h in the mesh's frame, a cell solid
/// when its centre is inside the mesh, and the solid cells merged greedily into boxes (runs
/// along one axis, then rows along the second, then slabs along the third; of the six axis
/// orders the one giving the fewest boxes), no box longer than `max_box_side`.
///
/// Bound, by construction: every point of a box lies within h·√3/2 of the mesh's solid (it is
/// within that of its cell's centre, which is inside). The other way, a feature thinner than a
/// cell may lose cells; MeasureDecomposition reports how far the mesh's surface is from the
/// boxes. (Bullet's HACD, the packaged library, took 150–270 s on the NDF rack and bridged the
/// mug's handle hole by 36 mm at its default settings; see README "Physics trials".)
struct DecompositionOptions {
  double voxel = 0.001;       ///< h [m]
  long max_cells = 50000000;  ///< the grid's cell count cap (memory: one byte per cell)
  /// The longest side of a box [m] (at least one cell). Long slabs have bounding spheres that
  /// pass MuJoCo's sphere test against most pieces near them, so every step tests those pairs
  /// again; shorter boxes of the same cells cost fewer tests (the real hanging trials ran 1.5×
  /// faster at 25 mm than uncapped; README "Physics trials"). The union is the same.
  double max_box_side = 0.025;
  /// @throws InvalidField naming the first field out of range.
  void Validate() const;
};

/// An axis-aligned box of the mesh's frame: centre and full size.
struct BoxPiece {
  Eigen::Vector3d centre, size;
};

/// What the pieces miss and what they add, against the mesh, measured at surface samples
/// `spacing` apart (so each is exact to within the spacing):
/// - `mesh_to_pieces`: the largest distance from a point of the mesh's surface to the union of
///   the boxes (a part of the object the physics does not have);
/// - `pieces_to_mesh`: the largest distance from a point of a box's surface to the mesh's solid
///   (material the physics adds; ≤ h·√3/2);
/// - `volume_ratio`: the boxes' summed volume over the mesh's (NaN for a mesh that is not closed).
struct DecompositionError {
  int pieces = 0;
  double voxel = 0, bound = 0;  ///< h and the bound h·√3/2 of pieces_to_mesh
  double mesh_to_pieces = 0, pieces_to_mesh = 0;
  double mesh_volume = 0, pieces_volume = 0, volume_ratio = 0;
  double spacing = 0;
};

/// The box pieces of `mesh` (closed or not: inside is the MeshSdf's pseudonormal sign).
/// @throws std::invalid_argument naming `what` when the mesh is empty, the grid would exceed
/// `max_cells` (saying which voxel would fit), or no cell centre lies inside the mesh.
std::vector<BoxPiece> DecomposeIntoBoxes(const TriangleMesh& mesh, const std::string& what,
                                         const DecompositionOptions& options = {});

DecompositionError MeasureDecomposition(const TriangleMesh& mesh,
                                        const std::vector<BoxPiece>& pieces, double voxel,
                                        double spacing = 0.001);

/// One line: "B boxes (h mm), mesh to boxes X mm, boxes to mesh Y mm (bound Z), volume xR".
std::string FormatDecompositionError(const DecompositionError& error);

}  // namespace placegrasp
