#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

// What the viewer pages (the result viewer, the trial replay) share: one self-contained HTML
// file from output/viewer/view.html with three.js inlined, a data block and a page script.

/// The page: `data` in its JSON block, `script` (a module) drawing it.
std::string ViewerPage(const std::string& title, const nlohmann::json& data, const char* script);

/// A pose as the 16 numbers of its matrix in column-major order (three.js Matrix4.fromArray).
nlohmann::json ColumnMajor(const Eigen::Isometry3d& pose);

/// {positions, triangles} of a mesh, positions rounded to 10 µm.
nlohmann::json MeshJson(const TriangleMesh& mesh);

}  // namespace placegrasp
