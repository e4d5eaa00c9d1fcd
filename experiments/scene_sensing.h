#pragma once

#include <string>
#include <vector>

#include "core/depth_camera.h"
#include "core/scene.h"
#include "core/sensed_geometry.h"
#include "core/simulated_camera.h"

namespace placegrasp {

/// How `placegrasp sense` films a scene.
struct SenseOptions {
  int cameras = 2;  ///< environment cameras around the workspace (the paper's cell has two)
  DepthNoise noise;
  SensingOptions sensing;  ///< written into the sensor-only scene (method, voxel, region)
  /// @throws std::invalid_argument naming the option out of range.
  void Validate() const;
};

/// Simulated sensor data of a scene: the environment filmed alone by the surrounding cameras
/// (as if scanned before the object was set down), and the object filmed in place by the
/// multiview detector's cameras with its mask.
struct SceneCapture {
  SensorData environment, object;
  Eigen::AlignedBox3d workspace;  ///< what the cameras aim at and the TSDF region
};

/// The box where the gripper can be: the object at x0 and at the nominal placement, grown by
/// the gripper's reach, clipped to the environment's bounds grown by 2 cm.
Eigen::AlignedBox3d Workspace(const Scene& scene);

/// Renders the capture of `scene` with `options` (seeded by options.noise.seed).
/// @throws std::invalid_argument for invalid options or a scene with sensed parts already.
SceneCapture CaptureScene(const Scene& scene, const SenseOptions& options);

/// The scene with its environment replaced by the part built from the capture (the object and
/// grasps unchanged), for comparing decisions against the true meshes.
Scene WithSensedEnvironment(const Scene& scene, const SceneCapture& capture,
                            const SensingOptions& sensing, SensingReport* report = nullptr);

/// Writes the capture into `dir` (created if missing) all together or not at all: per camera a
/// 16-bit PNG in millimetres and a float .npy in metres, per object view the same plus a mask
/// PNG, the back-projected clouds (environment.ply, object.ply), and scene.yaml: the sensor-only
/// scene (`depth:` environment entries, an object of `views:`, the `sensing:` block, and the
/// original placing set, gripper, d_safe, grasp source and sdf settings). Returns the files.
std::vector<std::string> WriteSceneCapture(const Scene& scene, const SceneCapture& capture,
                                           const SenseOptions& options, const std::string& dir);

}  // namespace placegrasp
