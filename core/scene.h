#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/depth_camera.h"
#include "core/gripper.h"
#include "core/part_labels.h"
#include "core/placing_set.h"
#include "core/procedural_meshes.h"
#include "core/sensing_options.h"
#include "core/signed_distance_field.h"
#include "core/triangle_mesh.h"

namespace placegrasp {

/// One environment body: a primitive (DESIGN §2), a mesh, or a field built from sensor data,
/// placed by X_WP.
struct EnvironmentPart {
  enum class Shape { kBox, kSphere, kCylinder, kCapsule, kMesh, kField };
  Shape shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box
  double radius = 0, length = 0;                   ///< sphere, cylinder, capsule
  std::string mesh_path;                           ///< as written in the file, or how it was made
  double scale = 1.0;
  TriangleMesh mesh;  ///< mesh parts: loaded and scaled, in the part's frame; field parts: the
                      ///< surface of the field's body (export and exact checks)
  std::shared_ptr<const SignedDistanceField> field;  ///< field parts, in world
  std::vector<Eigen::Vector3d> field_pieces;         ///< field parts: a point in every piece
  bool sensed = false;  ///< built from sensor data (it has no file of its own)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  std::string name;  ///< "environment[i]" or the entry's `name:`

  /// The part as a triangle mesh in world (primitives tessellated; for export).
  TriangleMesh WorldMesh() const;
};

/// What kind of object a scene holds, for part labels: `mug` (handle, rim, body, bottom),
/// `connector` (top, side) or none.
enum class ObjectKind { kNone, kMug, kConnector };
const char* ToString(ObjectKind kind);
/// @throws std::invalid_argument "unknown kind 'K'; use mug, connector or none".
ObjectKind ObjectKindFromString(const std::string& kind);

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
  /// instead of rendering mesh_O (then the Poisson reconstruction from them and its clouds).
  std::vector<DepthImage> views;
  std::vector<std::string> view_names;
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
  /// What building the sensed environment and object did, when the scene has sensor entries.
  std::optional<SensingReport> environment_sensing, object_sensing;
};

/// Loads and fully validates a scene file; relative paths are resolved against its folder.
/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong and what to do" for unknown keys,
/// wrong types, NaN, non-orthonormal rotations, empty or reversed ranges, non-positive steps,
/// missing files and implausible mesh units. `progress` draws progress bars while sensed fields
/// are built (TSDF fusion, Poisson reconstruction).
Scene LoadScene(const std::string& path, bool progress = false);

/// The scene as YAML in the format LoadScene reads (poses as `matrix`, full precision). Paths
/// are written as given; `grasps_file` replaces the grasp source when non-empty.
std::string SceneToYaml(const Scene& scene, const std::string& grasps_file = "");

}  // namespace placegrasp
