#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/geometry/procedural_meshes.h"
#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

/// A mug's revolution axis and body in its object frame O: the axis runs from `base` (the
/// bottom's centre) along the unit `axis` towards the opening, for `height`; the body's outer
/// radius is `body_radius`.
struct MugFrame {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double height = 0;
  double body_radius = 0;
};

/// The procedural mug's frame, exact: axis z from 0 to the height, outer radius.
MugFrame ProceduralMugFrame(const MugParameters& mug);

/// An estimate for a real mug mesh standing upright in its frame (the axis along +z_O, the
/// convention of YCB and Google Scanned Objects): base and height from the z extent; over the
/// surface in the middle third of the height (area-weighted face centroids, where the handle
/// is a small share of the area), the axis through the median x and y, and the body radius as
/// the 75th percentile of the distance to it (outer and inner wall have about equal area, the
/// handle lies beyond); then once more without what lies beyond that body, the axis now through
/// the middle of the body's extent (1st to 99th percentile).
/// @throws std::invalid_argument when the mesh is empty or flat.
MugFrame EstimateMugFrame(const TriangleMesh& mesh_O);

/// The part a grasp holds, from its centre p_O (the TCP in O): `handle` when it lies more than
/// 3 mm outside the body radius (on the procedural mug only the handle does), else `rim`
/// within the top fifth of the height, `bottom` within the lowest tenth, `body` otherwise.
std::string MugPart(const MugFrame& mug, const Eigen::Vector3d& p_O);

/// `top` when the approach direction is within 30° of the insertion axis (both unit, same
/// frame), else `side`.
std::string ConnectorPart(const Eigen::Vector3d& approach, const Eigen::Vector3d& insertion_axis);

}  // namespace placegrasp
