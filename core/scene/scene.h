#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/procedural_meshes.h"
#include "core/geometry/triangle_mesh.h"
#include "core/grasps/gripper.h"
#include "core/grasps/part_labels.h"
#include "core/placement/object_clearance.h"
#include "core/placement/placing_set.h"
#include "core/scene/task_spec.h"
#include "core/sdf/environment_part.h"
#include "core/sdf/signed_distance_field.h"
#include "core/sensing/depth_camera.h"
#include "core/sensing/sensed_geometry.h"
#include "core/sensing/sensing_options.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// What kind of object a scene holds, for part labels: `mug` (handle, rim, body, bottom),
/// `connector` (top, side) or none.
enum class ObjectKind { kNone, kMug, kConnector };
inline constexpr EnumName<ObjectKind> kObjectKindNames[] = {
    {ObjectKind::kMug, "mug"}, {ObjectKind::kConnector, "connector"}, {ObjectKind::kNone, "none"}};
inline const char* ToString(ObjectKind kind) { return NameOf(kObjectKindNames, kind); }
/// @throws std::invalid_argument "unknown object kind 'K'; use mug, connector or none".
inline ObjectKind ObjectKindFromString(const std::string& kind) {
  return ValueOf(kObjectKindNames, kind, "object kind");
}

struct SceneObject {
  std::optional<MugParameters> procedural_mug;  ///< set when the object is `procedural: {mug}`
  ObjectKind kind = ObjectKind::kNone;          ///< `kind:`; a procedural mug is a mug
  std::optional<MugFrame> mug_frame;            ///< `mug_frame:` as stated; else estimated
  Eigen::Vector3d insertion_axis_O = -Eigen::Vector3d::UnitZ();  ///< connectors, in O
  std::string mesh_path;
  double scale = 1.0;
  TriangleMesh mesh_O;                                      ///< in the object frame, scaled
  Eigen::Isometry3d X_WO0 = Eigen::Isometry3d::Identity();  ///< x0
  /// A sensed object: its masked depth images (world poses), which the multiview detector reads
  /// instead of rendering mesh_O, and its clouds; BuildSensedParts reconstructs mesh_O from them.
  SensorData sensors;
  bool sensed = false;
};

/// Where the grasp candidates come from: a file, or a detector run on the object.
struct GraspSource {
  std::string file;      ///< resolved path, or empty
  std::string detector;  ///< "antipodal" or "multiview", or empty
  int count = 200;
  std::uint64_t seed = 0;
  double friction = 0.5;  ///< Coulomb μ of the contacts
  int views = 3;          ///< multiview: one top view and views − 1 side views
};

/// Discretisation settings: grid voxel and padding, gripper surface sample spacing, memory cap.
struct SdfOptions {
  double voxel = 0.002;
  double padding = 0.03;
  double sample_spacing = 0.004;
  double max_memory_mb = 2048;
  /// @throws std::invalid_argument naming the field that is not positive and finite.
  void Validate() const;
};

/// A whole task (DESIGN §6): the object at x0, the environment, S_f, the gripper, d_safe, the
/// grasp source and the SDF settings.
struct Scene {
  std::string path;  ///< the scene file, if loaded from one
  SceneObject object;
  std::vector<EnvironmentPart> environment;
  PlacingSet placing_set;
  GripperGeometry gripper;
  double d_safe = 0.005;
  GraspSource grasps;
  SdfOptions sdf;
  SensingOptions sensing;
  std::optional<TaskSpec> task;  ///< `task:`, what a physics trial judges; none when unstated
  MotionSettings motion;         ///< `motion:`
  ObjectClearanceSettings object_clearance;  ///< `object_clearance:` (off by default)
  /// The environment's `points:` and `depth:` entries; BuildSensedParts makes them one part.
  SensorData environment_sensors;
  /// What building the sensed environment and object did, when the scene has sensor entries.
  std::optional<SensingReport> environment_sensing, object_sensing;
};

/// Reads and fully validates a scene file; relative paths are resolved against its folder.
/// Sensor entries are read (images, clouds) but not yet built into fields: see BuildSensedParts.
/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong and what to do" for unknown keys,
/// wrong types, NaN, non-orthonormal rotations, empty or reversed ranges, non-positive steps,
/// missing files and implausible mesh units.
Scene ReadScene(const std::string& path);

/// Builds what the scene's sensor entries stand for: the environment part of
/// `environment_sensors` (TSDF or Poisson, as `sensing.method` says) and a sensed object's mesh
/// (Poisson), recording what each build did; a scene without sensor entries is left as it is.
/// `progress` draws progress bars over the fused views and the Poisson stages.
/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong" naming the entries.
void BuildSensedParts(Scene* scene, bool progress = false);

/// A file of one `gripper:` mapping, read as a scene file's (paths relative to the file).
/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong".
GripperGeometry ReadGripperFile(const std::string& path);

/// ReadScene, then BuildSensedParts: the scene ready for the filter.
Scene LoadScene(const std::string& path, bool progress = false);

/// The scene as YAML in the format LoadScene reads (poses as `matrix`, full precision). Paths
/// are written as given; `grasps_file` replaces the grasp source when non-empty.
std::string SceneToYaml(const Scene& scene, const std::string& grasps_file = "");

}  // namespace placegrasp
