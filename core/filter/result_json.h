#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/scene/scene.h"
#include "core/filter/filter_run.h"

namespace placegrasp {

/// The result file of `placegrasp filter` (DESIGN §6; fields documented in README "Result
/// format").
nlohmann::json ResultToJson(const Scene& scene, const FilterRun& run);

}  // namespace placegrasp
