#pragma once

#include <string>
#include <vector>

#include "core/scene.h"

namespace placegrasp {

/// Names of the built-in tasks `placegrasp demo --task` accepts.
std::vector<std::string> DefaultTaskNames();

/// A built-in task made of procedural geometry only.
/// @throws std::invalid_argument for an unknown name, listing the known ones.
Scene DefaultTask(const std::string& name);

/// Mug hanging (the paper's Figure 2): a procedural mug upright on a table, a rack (base, post,
/// two pegs tilted 15° up, another mug already hanging on the second) and the placing set
/// "translations along the first peg × rotations about it".
/// Grasps come from the seeded antipodal sampler on the mug.
Scene MugHangingTask();

}  // namespace placegrasp
