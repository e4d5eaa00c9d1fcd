#pragma once

#include <yaml-cpp/yaml.h>

#include "core/io/yaml_reader.h"
#include "core/placement/object_clearance.h"
#include "core/scene/task_spec.h"

namespace placegrasp {

/// Reads the scene's `task:` block (README "Scene file"): `{type: hanging, support: NAME |
/// [NAMES]}`, `{type: placing, region: {size: [x, y, z], pose: POSE}}` or `{type: insertion,
/// entry: [x, y, z], axis: [x, y, z], depth: m, tolerance: m}`.
/// @throws std::invalid_argument "FILE:LINE: task.KEY: ..." for a missing or malformed key.
TaskSpec ReadTask(const YamlReader& in, const YAML::Node& node);

/// Reads `motion: {approach, lift, place_leg, retreat, place_direction, release}`, each
/// optional (place_direction defaults to `default_direction`), or `motion: none`: no checks.
MotionSettings ReadMotion(const YamlReader& in, const YAML::Node& node,
                          const Eigen::Vector3d& default_direction);

/// Reads `object_clearance: {margin, spacing, except}` (each optional; `except` one part name or
/// a list, each one of `part_names`) or `object_clearance: off`.
ObjectClearanceSettings ReadObjectClearance(const YamlReader& in, const YAML::Node& node,
                                            const std::vector<std::string>& part_names);

}  // namespace placegrasp
