#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/filter/filter_run.h"
#include "core/scene/scene.h"

namespace placegrasp {

/// The result file of `placegrasp filter` (DESIGN §6; fields documented in README "Result
/// format").
nlohmann::json ResultToJson(const Scene& scene, const FilterRun& run);

}  // namespace placegrasp
