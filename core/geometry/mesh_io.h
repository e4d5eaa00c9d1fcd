#pragma once

#include <string>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

/// Reads OBJ/STL/PLY/DAE/GLB (anything assimp reads) into one triangle mesh in the file's own
/// coordinates: every node's transform is applied, sub-meshes are merged, points and lines are
/// dropped, and COLLADA's up-axis is *not* rotated to Y-up (robotics files are Z-up as stored).
/// The file's declared unit is applied where assimp exposes it. No other scaling happens here.
/// @throws std::invalid_argument when the file is missing, unreadable, or holds no triangles.
TriangleMesh LoadMesh(const std::string& path);

/// Writes an ASCII PLY with per-vertex colours (when present) through assimp's exporter.
/// (Not binary: assimp 5.2's binary PLY exporter declares uchar colours but writes floats.)
/// Callers that need all-or-nothing outputs write through OutputFiles.
/// @throws std::runtime_error when the file cannot be written.
void WritePly(const TriangleMesh& mesh, const std::string& path);

}  // namespace placegrasp
