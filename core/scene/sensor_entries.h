#pragma once

// The scene file's sensor entries (DESIGN §6): depth images with their intrinsics and poses,
// point clouds, and the `sensing:` block. Read by scene_reader.cc; built by sensed_parts.cc.
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/io/yaml_reader.h"
#include "core/sensing/depth_camera.h"
#include "core/sensing/point_cloud.h"
#include "core/sensing/sensed_geometry.h"
#include "core/sensing/sensing_options.h"

namespace placegrasp {

/// A posed depth image: `depth`, `intrinsics`, `pose` (X_WC, OpenCV camera axes), optional
/// `depth_scale`, and for an object view its `mask`.
DepthImage ReadDepthView(const YamlReader& in, const YAML::Node& node, const std::string& key,
                         bool object_view);

/// A `points:` cloud file, scaled by the entry's `scale:`.
PointCloud ReadCloud(const YamlReader& in, const YAML::Node& node, const YAML::Node& scale_node,
                     const std::string& key);

/// Whether an environment entry is sensor data (`points:` or `depth:`) rather than a body.
bool IsSensorEntry(const YAML::Node& node);

/// An environment entry with `points:` or `depth:`, added to `data`.
void ReadSensorEntry(const YamlReader& in, const YAML::Node& node, const std::string& key,
                     SensorData* data);

/// The `sensing:` block.
SensingOptions ReadSensing(const YamlReader& in, const YAML::Node& node);

}  // namespace placegrasp
