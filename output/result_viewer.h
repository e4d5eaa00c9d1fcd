#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/scene/scene.h"

namespace placegrasp {

/// The viewer page of a filter result (README "Viewer"): one self-contained HTML file, three.js
/// inlined, that opens from disk with no server and no network. It draws the environment, the
/// object at x0, every grasp as a gripper (green feasible, red infeasible, yellow selected), and,
/// behind toggles, the selected grasp at its witness g_f holding the object at x_f and a frame at
/// every sampled x_f of the placing set (at most kMaxPlacementFrames, evenly spaced).
/// `result` is what ResultToJson writes; `scene` is the scene it was run on.
/// @throws std::invalid_argument naming the field of `result` that is missing or malformed
/// (nlohmann::json::type_error for a field of another type; ResultFileViewerPage turns it into
/// a sentence).
std::string ResultViewerPage(const Scene& scene, const nlohmann::json& result,
                             const std::string& title);

inline constexpr size_t kMaxPlacementFrames = 2000;

/// Reads a result file and the scene it names (its `scene` path, as given or relative to the
/// result's folder) and returns its viewer page.
/// @throws std::invalid_argument naming the file and what is wrong with it.
std::string ResultFileViewerPage(const std::string& result_path);

}  // namespace placegrasp
