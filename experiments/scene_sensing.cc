#include "experiments/scene_sensing.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/depth_image_io.h"
#include "core/gripper.h"
#include "core/mesh_sdf.h"
#include "core/multiview_detector.h"
#include "core/npy_array.h"

namespace placegrasp {
namespace {

constexpr double kPngDepthScale = 0.001;  // millimetres, as depth cameras write them
constexpr double kEnvironmentMargin = 0.02;

// Farthest gripper point from the TCP, fully open.
double GripperReach(const GripperGeometry& gripper) {
  double reach = 0;
  for (const GripperBox& box : GripperModel(gripper, 0.004).Boxes(gripper.max_opening)) {
    reach = std::max(reach, box.X_GB.translation().norm() + 0.5 * box.size.norm());
  }
  return reach;
}

TriangleMesh EnvironmentMesh(const Scene& scene) {
  TriangleMesh mesh;
  for (const EnvironmentPart& part : scene.environment) {
    if (part.sensed) throw std::invalid_argument("the scene's environment is already sensed");
    mesh.Append(part.WorldMesh());
  }
  return mesh;
}

YAML::Node IntrinsicsNode(const CameraIntrinsics& K) {
  YAML::Node node;
  node["width"] = K.width, node["height"] = K.height;
  node["fx"] = K.fx, node["fy"] = K.fy, node["cx"] = K.cx, node["cy"] = K.cy;
  return node;
}

YAML::Node PoseNode(const Eigen::Isometry3d& pose) {
  YAML::Node matrix;
  for (int r = 0; r < 4; ++r) {
    YAML::Node row;
    for (int c = 0; c < 4; ++c) row.push_back(pose.matrix()(r, c));
    row.SetStyle(YAML::EmitterStyle::Flow);
    matrix.push_back(row);
  }
  YAML::Node node;
  node["matrix"] = matrix;
  return node;
}

YAML::Node Vector(const Eigen::Vector3d& v) {
  YAML::Node node;
  for (int i = 0; i < 3; ++i) node.push_back(v[i]);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

void AddImage(OutputFiles* outputs, const std::filesystem::path& dir, const std::string& stem,
              const DepthImage& image, bool with_mask, std::vector<std::string>* written) {
  const int w = image.intrinsics.width, h = image.intrinsics.height;
  const std::string png = (dir / (stem + ".png")).string(), npy = (dir / (stem + ".npy")).string();
  outputs->Add(png,
               [&](const std::string& t) { WriteDepthPng(t, w, h, image.depth, kPngDepthScale); });
  outputs->Add(npy, [&](const std::string& t) {
    WriteNpy(t, {static_cast<size_t>(h), static_cast<size_t>(w)},
             std::vector<double>(image.depth.begin(), image.depth.end()));
  });
  written->push_back(png), written->push_back(npy);
  if (with_mask) {
    const std::string mask = (dir / (stem + "_mask.png")).string();
    outputs->Add(mask, [&](const std::string& t) { WriteMaskPng(t, w, h, image.mask); });
    written->push_back(mask);
  }
}

YAML::Node DepthEntry(const std::string& stem, const DepthImage& image, bool with_mask) {
  YAML::Node node;
  node["depth"] = stem + ".png";
  node["depth_scale"] = kPngDepthScale;
  if (with_mask) node["mask"] = stem + "_mask.png";
  node["intrinsics"] = IntrinsicsNode(image.intrinsics);
  node["intrinsics"].SetStyle(YAML::EmitterStyle::Flow);
  node["pose"] = PoseNode(image.X_WC);
  return node;
}

// Workspace() with the environment's world mesh already at hand.
Eigen::AlignedBox3d WorkspaceIn(const Scene& scene, const TriangleMesh& environment_W) {
  const TriangleMesh at_start = scene.object.mesh_O.Transformed(scene.object.X_WO0);
  Eigen::AlignedBox3d box = at_start.Bounds();
  if (scene.placing_set.parametrised()) {
    box.extend(scene.object.mesh_O.Transformed(scene.placing_set.nominal()).Bounds());
  } else {
    for (const Eigen::Isometry3d& pose : scene.placing_set.poses()) {
      box.extend(scene.object.mesh_O.Transformed(pose).Bounds());
    }
  }
  const double reach = GripperReach(scene.gripper);
  box.min().array() -= reach;
  box.max().array() += reach;
  Eigen::AlignedBox3d environment = environment_W.Bounds();
  environment.min().array() -= kEnvironmentMargin;
  environment.max().array() += kEnvironmentMargin;
  return box.intersection(environment);
}

}  // namespace

void SenseOptions::Validate() const {
  if (cameras < 1 || cameras > 64) {
    throw std::invalid_argument("--cameras must be between 1 and 64, got " +
                                std::to_string(cameras));
  }
  noise.Validate();
  sensing.poisson.Validate();
}

Eigen::AlignedBox3d Workspace(const Scene& scene) {
  return WorkspaceIn(scene, EnvironmentMesh(scene));
}

SceneCapture CaptureScene(const Scene& scene, const SenseOptions& options) {
  options.Validate();
  SceneCapture capture;
  const TriangleMesh environment_W = EnvironmentMesh(scene);
  capture.workspace = WorkspaceIn(scene, environment_W);
  if (capture.workspace.isEmpty()) {
    throw std::invalid_argument("the object and its placements lie outside the environment");
  }
  const TriangleMesh object_W = scene.object.mesh_O.Transformed(scene.object.X_WO0);
  TriangleMesh everything = environment_W;
  everything.Append(object_W);
  const MeshSdf environment(environment_W, "the environment"), object(object_W, "the object"),
      together(everything, "the scene");
  std::uint64_t stream = 0;
  const auto cameras = SurroundingCameras(capture.workspace, options.cameras);
  for (size_t c = 0; c < cameras.size(); ++c) {
    capture.environment.views.push_back(SimulateDepth(environment, nullptr, cameras[c].first,
                                                      cameras[c].second, options.noise, stream++));
    capture.environment.view_names.push_back("environment camera " + std::to_string(c));
  }
  MultiviewOptions detector;
  detector.views = scene.grasps.views;
  const auto object_cameras = DetectorCameras(object_W, detector);
  for (size_t c = 0; c < object_cameras.size(); ++c) {
    capture.object.views.push_back(SimulateDepth(together, &object, object_cameras[c].first,
                                                 object_cameras[c].second, options.noise,
                                                 stream++));
    capture.object.view_names.push_back("object view " + std::to_string(c));
  }
  return capture;
}

Scene WithSensedEnvironment(const Scene& scene, const SceneCapture& capture,
                            const SensingOptions& sensing, SensingReport* report) {
  Scene sensed = scene;
  SensingOptions options = sensing;
  if (options.tsdf.region.isEmpty()) options.tsdf.region = capture.workspace;
  sensed.environment = {BuildSensedEnvironment(capture.environment, options, report)};
  return sensed;
}

std::vector<std::string> WriteSceneCapture(const Scene& scene, const SceneCapture& capture,
                                           const SenseOptions& options, const std::string& dir) {
  const std::filesystem::path folder(dir);
  std::filesystem::create_directories(folder);
  OutputFiles outputs;
  std::vector<std::string> written;
  YAML::Node root = YAML::Load(SceneToYaml(scene));
  YAML::Node environment;
  for (size_t c = 0; c < capture.environment.views.size(); ++c) {
    const std::string stem = "environment_camera" + std::to_string(c);
    AddImage(&outputs, folder, stem, capture.environment.views[c], false, &written);
    environment.push_back(DepthEntry(stem, capture.environment.views[c], false));
  }
  root["environment"] = environment;
  YAML::Node object = root["object"];
  for (const char* key : {"mesh", "procedural", "scale"}) object.remove(key);
  YAML::Node views;
  for (size_t c = 0; c < capture.object.views.size(); ++c) {
    const std::string stem = "object_view" + std::to_string(c);
    AddImage(&outputs, folder, stem, capture.object.views[c], true, &written);
    views.push_back(DepthEntry(stem, capture.object.views[c], true));
  }
  object["views"] = views;
  YAML::Node sensing;
  sensing["method"] = ToString(options.sensing.method);
  sensing["voxel"] = options.sensing.tsdf.voxel;
  sensing["unobserved"] = options.sensing.unobserved_occupied ? "occupied" : "free";
  YAML::Node region;
  region["min"] = Vector(capture.workspace.min());
  region["max"] = Vector(capture.workspace.max());
  sensing["region"] = region;
  sensing["poisson"]["solver"] = ToString(options.sensing.poisson.solver);
  sensing["poisson"]["cell"] = options.sensing.poisson.cell;
  root["sensing"] = sensing;

  const PointCloud environment_cloud = SensedPoints(capture.environment, false),
                   object_cloud = SensedPoints(capture.object, true);
  for (const auto& [name, cloud] :
       {std::pair{"environment.ply", &environment_cloud}, {"object.ply", &object_cloud}}) {
    const std::string path = (folder / name).string();
    outputs.Add(path, [&](const std::string& t) { WritePointCloudPly(*cloud, t); });
    written.push_back(path);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << root;
  const std::string scene_path = (folder / "scene.yaml").string();
  outputs.AddText(scene_path, std::string(out.c_str()) + "\n");
  written.push_back(scene_path);
  outputs.Commit();
  return written;
}

}  // namespace placegrasp
