#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/scene/scene.h"

namespace placegrasp {

/// The replay page of physics trials (README "Physics trials"): one self-contained HTML file
/// that draws the static scene and replays each trial from its keyframes (the gripper's boxes
/// and the object over time), with play/pause, a time slider, a stage timeline and a trial
/// picker. `trials` is what TrialReportToJson writes, with keyframes.
/// @throws std::invalid_argument naming the trial whose keyframes are missing or malformed.
std::string TrialReplayPage(const Scene& scene, const nlohmann::json& trials,
                            const std::string& title);

}  // namespace placegrasp
