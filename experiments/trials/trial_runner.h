#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.h"
#include "sim/box_decomposition.h"
#include "sim/physics_settings.h"
#include "sim/trial.h"

namespace placegrasp {

/// Which grasps of a filter result to execute, and how (README "Physics trials").
struct TrialRequest {
  std::optional<int> grasp;  ///< this grasp id; else the result's selected grasp
  bool all = false;          ///< every feasible grasp instead
  PhysicsSettings physics;
  bool keyframes = false;  ///< record them (the replay page needs them)
  bool progress = false;
  /// @throws InvalidField naming the first field out of range ("grasp" with "all").
  void Validate() const;
};

struct TrialReport {
  std::string scene, result;  ///< the files, as given
  PhysicsSettings physics;
  std::vector<std::pair<std::string, DecompositionError>> pieces;
  std::vector<TrialOutcome> trials;
};

/// Executes the requested grasps of `result` (what ResultToJson writes) with their witness x_f
/// on the true `scene`, in parallel over grasps (one physics model per worker).
/// @throws std::invalid_argument when the scene has no task, the result has no selected grasp
/// (or the named grasp is missing or has no witness), naming what to do.
TrialReport RunTrials(const Scene& scene, const nlohmann::json& result,
                      const TrialRequest& request);

/// trial.json (README "Physics trials"): the physics settings and pieces, one entry per trial
/// (grasp, success, stage, reason, final pose, error from x_f, simulated time, and keyframes when
/// recorded) and the count of trials per stage.
nlohmann::json TrialReportToJson(const TrialReport& report);

}  // namespace placegrasp
