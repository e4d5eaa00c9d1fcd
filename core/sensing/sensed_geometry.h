#pragma once

#include <string>
#include <vector>

#include "core/sdf/environment_part.h"
#include "core/sensing/depth_camera.h"
#include "core/sensing/point_cloud.h"
#include "core/sensing/sensing_options.h"

namespace placegrasp {

/// Sensor data of one body: posed depth images (with masks for an object) and point clouds.
struct SensorData {
  std::vector<DepthImage> views;
  std::vector<std::string> view_names;  ///< "environment[2] (cam0.png)" etc.
  PointCloud cloud;                     ///< all `points:` entries merged (world frame)
  std::string origin;  ///< "FILE:LINE: KEY" of the entries, for errors of the build
  bool empty() const { return views.empty() && cloud.points.empty(); }
};

/// The world points seen in `image` (only its masked pixels when `masked_only`), each with the
/// unit normal of its pixel neighbourhood facing the camera; pixels whose four neighbours do not
/// all have depth within `max_jump` [m] of theirs get no normal and are skipped.
PointCloud BackProject(const DepthImage& image, bool masked_only, double max_jump = 0.01);

/// The data's clouds and its images back-projected (masked pixels only when `masked_only`)
/// together; when a given cloud has no normals, nobody's are kept, so that Poisson estimates
/// them all alike.
PointCloud SensedPoints(const SensorData& data, bool masked_only);

/// Builds the environment part of the sensor data with `options.method`: an
/// EnvironmentPart::Shape::kField part (the OccupancySdf of the fused volume) for TSDF, a
/// kMesh part (the reconstructed surface) for Poisson.
/// @throws std::invalid_argument naming what is missing or wrong: TSDF without depth images or
/// with `points:` entries, no surface seen, a region too large for memory, a failed solve.
EnvironmentPart BuildSensedEnvironment(const SensorData& data, const SensingOptions& options,
                                       SensingReport* report = nullptr);

/// The object's surface in world from its sensor data (masked depth pixels and clouds), by
/// Poisson reconstruction with options.poisson.
/// @throws std::invalid_argument as ReconstructSurface, or when the masks select no pixel.
TriangleMesh ReconstructSensedObject(const SensorData& data, const SensingOptions& options,
                                     SensingReport* report = nullptr);

}  // namespace placegrasp
