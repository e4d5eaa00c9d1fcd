// Scene files (DESIGN §6): parsing with full validation, and writing.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/depth_image_io.h"
#include "core/mesh_io.h"
#include "core/mesh_report.h"
#include "core/pose.h"
#include "core/procedural_meshes.h"
#include "core/scene.h"
#include "core/sensed_geometry.h"
#include "core/yaml_file.h"

namespace placegrasp {

const char* ToString(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kMug:
      return "mug";
    case ObjectKind::kConnector:
      return "connector";
    case ObjectKind::kNone:
      return "none";
  }
  return "?";
}

ObjectKind ObjectKindFromString(const std::string& kind) {
  for (ObjectKind k : {ObjectKind::kMug, ObjectKind::kConnector, ObjectKind::kNone}) {
    if (kind == ToString(k)) return k;
  }
  throw std::invalid_argument("unknown kind '" + kind + "'; use mug, connector or none");
}

namespace {

// The positive-length keys of the mug, gripper and sdf sections. Each table serves reading,
// writing and the lists of allowed keys, so a new field is added in one place.
template <typename T>
using LengthFields = std::vector<std::pair<const char*, double T::*>>;

const LengthFields<MugParameters> kMugFields = {
    {"radius", &MugParameters::radius},
    {"height", &MugParameters::height},
    {"wall", &MugParameters::wall},
    {"bottom", &MugParameters::bottom},
    {"handle_radius", &MugParameters::handle_radius},
    {"handle_thickness", &MugParameters::handle_thickness},
    {"handle_height", &MugParameters::handle_height}};
const LengthFields<GripperGeometry> kGripperFields = {
    {"finger_length", &GripperGeometry::finger_length},
    {"finger_width", &GripperGeometry::finger_width},
    {"finger_thickness", &GripperGeometry::finger_thickness},
    {"max_opening", &GripperGeometry::max_opening}};
const LengthFields<SdfOptions> kSdfFields = {{"voxel", &SdfOptions::voxel},
                                             {"padding", &SdfOptions::padding},
                                             {"sample_spacing", &SdfOptions::sample_spacing},
                                             {"max_memory_mb", &SdfOptions::max_memory_mb}};

template <typename T>
std::set<std::string> KeysOf(const LengthFields<T>& fields, std::set<std::string> others) {
  for (const auto& field : fields) others.insert(field.first);
  return others;
}

// Reads values from a YAML document; every error names the file, the line and the key path.
class SceneReader {
 public:
  SceneReader(std::string file, std::filesystem::path directory)
      : file_(std::move(file)), directory_(std::move(directory)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    throw std::invalid_argument(file_ + ":" + (line > 0 ? std::to_string(line) : "?") + ": " + key +
                                ": " + message);
  }

  void ExpectMap(const YAML::Node& node, const std::string& key,
                 const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail(node, key, "expected a mapping of keys");
    std::set<std::string> seen;  // yaml-cpp keeps the first of repeated keys without a word
    for (const auto& entry : node) {
      const std::string name = entry.first.as<std::string>();
      if (!seen.insert(name).second) {
        Fail(entry.first, key.empty() ? name : key + "." + name, "is given twice; keep one");
      }
      if (!allowed.count(name)) {
        std::string expected;
        for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
        Fail(entry.first, key.empty() ? name : key + "." + name,
             "unknown key; expected one of " + expected);
      }
    }
  }

  YAML::Node Required(const YAML::Node& map, const std::string& name,
                      const std::string& key) const {
    const YAML::Node value = map[name];
    if (!value.IsDefined()) Fail(map, Join(key, name), "missing; this key is required");
    if (value.IsNull()) {  // point at the key: a null value's mark is the next token's line
      for (const auto& entry : map) {
        if (entry.first.Scalar() == name) Fail(entry.first, Join(key, name), "has no value");
      }
    }
    return value;
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "expected a number");
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) Fail(node, key, "must be a finite number, got " + node.Scalar());
    return value;
  }

  double Positive(const YAML::Node& node, const std::string& key) const {
    const double value = Number(node, key);
    if (!(value > 0)) Fail(node, key, "must be positive, got " + node.Scalar());
    return value;
  }

  std::vector<double> Numbers(const YAML::Node& node, const std::string& key,
                              size_t expected) const {
    if (!node.IsSequence())
      Fail(node, key, "expected a list of " + std::to_string(expected) + " numbers");
    if (node.size() != expected) {
      Fail(node, key,
           "expected " + std::to_string(expected) + " numbers, got " + std::to_string(node.size()));
    }
    std::vector<double> values;
    for (size_t i = 0; i < node.size(); ++i) {
      values.push_back(Number(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return values;
  }

  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& key) const {
    const auto v = Numbers(node, key, 3);
    return {v[0], v[1], v[2]};
  }

  // A unit vector, as written: a direction of another length is an input error, not rescaled.
  Eigen::Vector3d Direction(const YAML::Node& node, const std::string& key) const {
    const Eigen::Vector3d v = Vector3(node, key);
    if (std::abs(v.norm() - 1.0) > 1e-6) {
      std::ostringstream m;
      m << "must be a unit vector, got length " << v.norm();
      Fail(node, key, m.str());
    }
    return v;
  }

  // A 64-bit seed, read as an integer (doubles cannot hold every seed).
  std::uint64_t Seed(const YAML::Node& node, const std::string& key) const {
    const std::string text = node.IsScalar() ? node.Scalar() : "";
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
      Fail(node, key, "expected a whole number in [0, 2^64), got " + text);
    }
    try {
      return std::stoull(text);
    } catch (const std::exception&) {
      Fail(node, key, "expected a whole number in [0, 2^64), got " + text);
    }
  }

  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) Fail(node, key, "expected a non-empty string");
    return node.Scalar();
  }

  long Integer(const YAML::Node& node, const std::string& key, long lo, long hi) const {
    const double value = Number(node, key);
    if (value != std::floor(value) || value < lo || value > hi) {
      Fail(node, key,
           "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "], got " + node.Scalar());
    }
    return static_cast<long>(value);
  }

  Eigen::Isometry3d Pose(const YAML::Node& node, const std::string& key) const {
    ExpectMap(node, key, {"xyz", "rpy", "quat_wxyz", "matrix"});
    PoseComponents components;
    if (node["xyz"]) components.xyz = Numbers(node["xyz"], key + ".xyz", 3);
    if (node["rpy"]) components.rpy = Numbers(node["rpy"], key + ".rpy", 3);
    if (node["quat_wxyz"]) components.quat_wxyz = Numbers(node["quat_wxyz"], key + ".quat_wxyz", 4);
    if (node["matrix"]) {
      const YAML::Node rows = node["matrix"];
      if (!rows.IsSequence() || rows.size() != 4) Fail(rows, key + ".matrix", "expected 4 rows");
      components.matrix.emplace();
      for (size_t r = 0; r < 4; ++r) {
        components.matrix->push_back(
            Numbers(rows[r], key + ".matrix[" + std::to_string(r) + "]", 4));
      }
    }
    try {
      return PoseFromComponents(components, key);
    } catch (const std::invalid_argument& e) {
      Fail(node, key, StripPrefix(e.what(), key));
    }
  }

  // A path relative to the scene file's folder that must name an existing file.
  std::string ExistingFile(const YAML::Node& node, const std::string& key) const {
    const std::filesystem::path given = String(node, key);
    const std::filesystem::path resolved = given.is_absolute() ? given : directory_ / given;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec)) {
      Fail(node, key, "file '" + resolved.string() + "' does not exist");
    }
    return resolved.string();
  }

  TriangleMesh Mesh(const YAML::Node& mesh_node, const YAML::Node& scale_node, double* scale,
                    MeshRole role, const std::string& key) const {
    const std::string path = ExistingFile(mesh_node, key + ".mesh");
    *scale = scale_node ? Positive(scale_node, key + ".scale") : 1.0;
    TriangleMesh mesh;
    try {
      mesh = LoadMesh(path).Scaled(*scale);
      CheckMeshPlausible(AnalyseMesh(mesh), role, "mesh '" + path + "'");
    } catch (const std::invalid_argument& e) {
      Fail(mesh_node, key + ".mesh", e.what());
    }
    return mesh;
  }

  // Sets every field of the table that the mapping gives (each must be positive).
  template <typename T>
  void ReadLengths(const YAML::Node& node, const std::string& key, const LengthFields<T>& fields,
                   T* target) const {
    for (const auto& [name, member] : fields) {
      if (node[name]) target->*member = Positive(node[name], key + "." + name);
    }
  }

  static std::string Join(const std::string& key, const std::string& name) {
    return key.empty() ? name : key + "." + name;
  }

 private:
  static std::string StripPrefix(const std::string& message, const std::string& key) {
    return message.rfind(key, 0) == 0 ? message.substr(key.size() + (message[key.size()] == ' '))
                                      : message;
  }

  std::string file_;
  std::filesystem::path directory_;
};

MugParameters ReadMug(const SceneReader& in, const YAML::Node& node, const std::string& key) {
  in.ExpectMap(node, key, KeysOf(kMugFields, {"type"}));
  const std::string type = in.String(in.Required(node, "type", key), key + ".type");
  if (type != "mug")
    in.Fail(node["type"], key + ".type",
            "unknown procedural object '" + type + "'; the known one is mug");
  MugParameters mug;
  in.ReadLengths(node, key, kMugFields, &mug);
  try {
    mug.Validate();
  } catch (const std::invalid_argument& e) {
    in.Fail(node, key, e.what());
  }
  return mug;
}

// ---- sensor entries (issue: environment and object from depth cameras and point clouds) ----

CameraIntrinsics ReadIntrinsics(const SceneReader& in, const YAML::Node& node,
                                const std::string& key) {
  in.ExpectMap(node, key, {"width", "height", "fx", "fy", "cx", "cy"});
  CameraIntrinsics K;
  K.width =
      static_cast<int>(in.Integer(in.Required(node, "width", key), key + ".width", 1, 100000));
  K.height =
      static_cast<int>(in.Integer(in.Required(node, "height", key), key + ".height", 1, 100000));
  K.fx = in.Positive(in.Required(node, "fx", key), key + ".fx");
  K.fy = in.Positive(in.Required(node, "fy", key), key + ".fy");
  K.cx = in.Number(in.Required(node, "cx", key), key + ".cx");
  K.cy = in.Number(in.Required(node, "cy", key), key + ".cy");
  return K;
}

// A posed depth image: `depth`, `intrinsics`, `pose` (X_WC, OpenCV camera axes), optional
// `depth_scale`, and for an object view its `mask`.
DepthImage ReadDepthView(const SceneReader& in, const YAML::Node& node, const std::string& key,
                         bool object_view) {
  std::set<std::string> keys = {"depth", "intrinsics", "pose", "depth_scale", "name"};
  if (object_view) keys.insert("mask");
  in.ExpectMap(node, key, keys);
  const std::string path = in.ExistingFile(in.Required(node, "depth", key), key + ".depth");
  const double scale =
      node["depth_scale"] ? in.Positive(node["depth_scale"], key + ".depth_scale") : 0.0;
  ImageValues values;
  try {
    values = ReadDepthImageFile(path, scale);
  } catch (const std::invalid_argument& e) {
    in.Fail(node["depth"], key + ".depth", e.what());
  }
  DepthImage image;
  const YAML::Node intrinsics = in.Required(node, "intrinsics", key);
  image.intrinsics = ReadIntrinsics(in, intrinsics, key + ".intrinsics");
  if (image.intrinsics.width != values.width || image.intrinsics.height != values.height) {
    in.Fail(intrinsics, key + ".intrinsics",
            "says " + std::to_string(image.intrinsics.width) + " x " +
                std::to_string(image.intrinsics.height) + " pixels but the image '" + path +
                "' has " + std::to_string(values.width) + " x " + std::to_string(values.height));
  }
  image.X_WC = in.Pose(in.Required(node, "pose", key), key + ".pose");
  image.depth.assign(values.values.begin(), values.values.end());
  image.mask.assign(image.depth.size(), 0);
  if (object_view) {
    const YAML::Node mask_node = in.Required(node, "mask", key);
    const std::string mask_path = in.ExistingFile(mask_node, key + ".mask");
    int width = 0, height = 0;
    try {
      image.mask = ReadMaskFile(mask_path, &width, &height);
    } catch (const std::invalid_argument& e) {
      in.Fail(mask_node, key + ".mask", e.what());
    }
    if (width != values.width || height != values.height) {
      in.Fail(mask_node, key + ".mask",
              "is " + std::to_string(width) + " x " + std::to_string(height) +
                  " pixels but its depth image is " + std::to_string(values.width) + " x " +
                  std::to_string(values.height));
    }
  }
  return image;
}

PointCloud ReadCloud(const SceneReader& in, const YAML::Node& node, const YAML::Node& scale_node,
                     const std::string& key) {
  const std::string path = in.ExistingFile(node, key + ".points");
  const double scale = scale_node ? in.Positive(scale_node, key + ".scale") : 1.0;
  try {
    return LoadPointCloud(path, scale);
  } catch (const std::invalid_argument& e) {
    in.Fail(node, key + ".points", e.what());
  }
}

// An environment entry with `points:` or `depth:`, added to `data`.
void ReadSensorEntry(const SceneReader& in, const YAML::Node& node, const std::string& key,
                     SensorData* data) {
  if (node["points"] && node["depth"]) in.Fail(node, key, "give either points or depth, not both");
  if (node["points"]) {
    in.ExpectMap(node, key, {"points", "scale", "name"});
    const PointCloud cloud = ReadCloud(in, node["points"], node["scale"], key);
    try {
      data->cloud.Append(cloud);
    } catch (const std::invalid_argument& e) {
      in.Fail(node["points"], key + ".points", e.what());
    }
    return;
  }
  data->views.push_back(ReadDepthView(in, node, key, false));
  data->view_names.push_back(key + " (" + node["depth"].Scalar() + ")");
}

bool IsSensorEntry(const YAML::Node& node) {
  return node.IsMap() && (node["points"] || node["depth"]);
}

SensingOptions ReadSensing(const SceneReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "sensing",
               {"method", "voxel", "truncation", "unobserved", "region", "padding", "max_memory_mb",
                "poisson"});
  SensingOptions o;
  if (node["method"]) {
    try {
      o.method = SensedFieldMethodFromString(in.String(node["method"], "sensing.method"));
    } catch (const std::invalid_argument& e) {
      in.Fail(node["method"], "sensing.method", e.what());
    }
  }
  if (node["voxel"]) o.tsdf.voxel = in.Positive(node["voxel"], "sensing.voxel");
  if (node["truncation"]) o.tsdf.truncation = in.Positive(node["truncation"], "sensing.truncation");
  if (node["max_memory_mb"]) {
    o.tsdf.max_memory_mb = in.Positive(node["max_memory_mb"], "sensing.max_memory_mb");
  }
  if (node["padding"]) {
    o.region_padding = in.Number(node["padding"], "sensing.padding");
    if (o.region_padding < 0) in.Fail(node["padding"], "sensing.padding", "must be ≥ 0 metres");
  }
  if (node["unobserved"]) {
    const std::string u = in.String(node["unobserved"], "sensing.unobserved");
    if (u != "occupied" && u != "free") {
      in.Fail(node["unobserved"], "sensing.unobserved",
              "must be occupied (conservative) or free, got '" + u + "'");
    }
    o.unobserved_occupied = u == "occupied";
  }
  if (node["region"]) {
    const YAML::Node r = node["region"];
    in.ExpectMap(r, "sensing.region", {"min", "max"});
    const Eigen::Vector3d lo =
        in.Vector3(in.Required(r, "min", "sensing.region"), "sensing.region.min");
    const Eigen::Vector3d hi =
        in.Vector3(in.Required(r, "max", "sensing.region"), "sensing.region.max");
    if (!(lo.array() < hi.array()).all()) {
      in.Fail(r, "sensing.region", "needs min < max on every axis");
    }
    o.tsdf.region = Eigen::AlignedBox3d(lo, hi);
  }
  if (node["poisson"]) {
    const YAML::Node p = node["poisson"];
    in.ExpectMap(p, "sensing.poisson",
                 {"solver", "cell", "normal_neighbours", "angle", "radius", "distance"});
    if (p["solver"]) {
      try {
        o.poisson.solver =
            PoissonSolverFromString(in.String(p["solver"], "sensing.poisson.solver"));
      } catch (const std::invalid_argument& e) {
        in.Fail(p["solver"], "sensing.poisson.solver", e.what());
      }
    }
    const std::pair<const char*, double PoissonOptions::*> lengths[] = {
        {"cell", &PoissonOptions::cell},
        {"angle", &PoissonOptions::angle},
        {"radius", &PoissonOptions::radius},
        {"distance", &PoissonOptions::distance}};
    for (const auto& [name, member] : lengths) {
      if (p[name]) o.poisson.*member = in.Positive(p[name], std::string("sensing.poisson.") + name);
    }
    if (p["normal_neighbours"]) {
      o.poisson.normal_neighbours = static_cast<int>(
          in.Integer(p["normal_neighbours"], "sensing.poisson.normal_neighbours", 6, 1000));
    }
  }
  try {
    o.poisson.Validate();
    if (!o.tsdf.region.isEmpty()) o.tsdf.Validate();
  } catch (const std::invalid_argument& e) {
    in.Fail(node, "sensing", e.what());
  }
  return o;
}

SceneObject ReadObject(const SceneReader& in, const YAML::Node& node, const SensingOptions& sensing,
                       std::optional<SensingReport>* report) {
  in.ExpectMap(node, "object",
               {"mesh", "procedural", "points", "views", "scale", "pose", "kind", "mug_frame",
                "insertion_axis"});
  SceneObject object;
  const bool sensed = node["points"] || node["views"];
  if ((node["mesh"] ? 1 : 0) + (node["procedural"] ? 1 : 0) + (sensed ? 1 : 0) > 1) {
    in.Fail(node, "object", "give one of mesh, procedural, or sensor data (points, views)");
  }
  object.X_WO0 = in.Pose(in.Required(node, "pose", "object"), "object.pose");
  if (sensed) {
    SensorData data;
    if (node["points"]) data.cloud = ReadCloud(in, node["points"], node["scale"], "object");
    if (node["views"]) {
      const YAML::Node views = node["views"];
      if (!views.IsSequence() || views.size() == 0) {
        in.Fail(views, "object.views", "expected a non-empty list of masked depth images");
      }
      for (size_t i = 0; i < views.size(); ++i) {
        const std::string key = "object.views[" + std::to_string(i) + "]";
        data.views.push_back(ReadDepthView(in, views[i], key, true));
        data.view_names.push_back(key + " (" + views[i]["depth"].Scalar() + ")");
      }
    }
    SensingReport built;
    try {
      object.mesh_O =
          ReconstructSensedObject(data, sensing, &built).Transformed(object.X_WO0.inverse());
    } catch (const std::invalid_argument& e) {
      in.Fail(node, "object", e.what());
    }
    *report = built;
    object.sensed = true;
    object.views = std::move(data.views);
    object.view_names = std::move(data.view_names);
    object.mesh_path =
        "Poisson reconstruction of " + std::to_string(built.poisson.used_points) + " sensed points";
  } else if (node["procedural"]) {
    if (node["scale"]) in.Fail(node["scale"], "object.scale", "applies to meshes only");
    object.procedural_mug = ReadMug(in, node["procedural"], "object.procedural");
    object.mesh_O = MugMesh(*object.procedural_mug);
  } else if (node["mesh"]) {
    object.mesh_O =
        in.Mesh(node["mesh"], node["scale"], &object.scale, MeshRole::kObject, "object");
    object.mesh_path = node["mesh"].Scalar();
  } else {
    in.Fail(
        node, "object",
        "needs `mesh: PATH`, `procedural: {type: mug, ...}`, `points: CLOUD` or `views: [...]`");
  }
  if (object.procedural_mug) object.kind = ObjectKind::kMug;
  if (node["kind"]) {
    try {
      object.kind = ObjectKindFromString(in.String(node["kind"], "object.kind"));
    } catch (const std::invalid_argument& e) {
      in.Fail(node["kind"], "object.kind", e.what());
    }
  }
  if (node["mug_frame"]) {
    if (object.kind != ObjectKind::kMug) {
      in.Fail(node["mug_frame"], "object.mug_frame", "applies to `kind: mug` only");
    }
    const YAML::Node f = node["mug_frame"];
    in.ExpectMap(f, "object.mug_frame", {"base", "axis", "height", "body_radius"});
    MugFrame frame;
    frame.base = in.Vector3(in.Required(f, "base", "object.mug_frame"), "object.mug_frame.base");
    frame.axis = in.Direction(in.Required(f, "axis", "object.mug_frame"), "object.mug_frame.axis");
    frame.height =
        in.Positive(in.Required(f, "height", "object.mug_frame"), "object.mug_frame.height");
    frame.body_radius = in.Positive(in.Required(f, "body_radius", "object.mug_frame"),
                                    "object.mug_frame.body_radius");
    object.mug_frame = frame;
  }
  if (node["insertion_axis"]) {
    if (object.kind != ObjectKind::kConnector) {
      in.Fail(node["insertion_axis"], "object.insertion_axis", "applies to `kind: connector` only");
    }
    object.insertion_axis_O = in.Direction(node["insertion_axis"], "object.insertion_axis");
  }
  return object;
}

EnvironmentPart ReadEnvironmentPart(const SceneReader& in, const YAML::Node& node,
                                    const std::string& key) {
  in.ExpectMap(node, key,
               {"mesh", "box", "sphere", "cylinder", "capsule", "pose", "scale", "name"});
  EnvironmentPart part;
  part.name = node["name"] ? in.String(node["name"], key + ".name") : key;
  int shapes = 0;
  for (const char* s : {"mesh", "box", "sphere", "cylinder", "capsule"}) shapes += node[s] ? 1 : 0;
  if (shapes != 1) {
    in.Fail(node, key, "needs exactly one of mesh, box, sphere, cylinder, capsule");
  }
  if (node["scale"] && !node["mesh"])
    in.Fail(node["scale"], key + ".scale", "applies to meshes only");
  if (node["mesh"]) {
    part.shape = EnvironmentPart::Shape::kMesh;
    part.mesh = in.Mesh(node["mesh"], node["scale"], &part.scale, MeshRole::kEnvironment, key);
    part.mesh_path = node["mesh"].Scalar();
  } else if (node["box"]) {
    part.shape = EnvironmentPart::Shape::kBox;
    in.ExpectMap(node["box"], key + ".box", {"size"});
    part.size = in.Vector3(in.Required(node["box"], "size", key + ".box"), key + ".box.size");
    for (int i = 0; i < 3; ++i) {
      if (!(part.size[i] > 0)) {
        in.Fail(node["box"]["size"], key + ".box.size", "every side must be positive");
      }
    }
  } else if (node["sphere"]) {
    part.shape = EnvironmentPart::Shape::kSphere;
    in.ExpectMap(node["sphere"], key + ".sphere", {"radius"});
    part.radius =
        in.Positive(in.Required(node["sphere"], "radius", key + ".sphere"), key + ".sphere.radius");
  } else {
    const bool cylinder = static_cast<bool>(node["cylinder"]);
    const std::string shape_key = key + (cylinder ? ".cylinder" : ".capsule");
    const YAML::Node shape = cylinder ? node["cylinder"] : node["capsule"];
    part.shape = cylinder ? EnvironmentPart::Shape::kCylinder : EnvironmentPart::Shape::kCapsule;
    in.ExpectMap(shape, shape_key, {"radius", "length"});
    part.radius = in.Positive(in.Required(shape, "radius", shape_key), shape_key + ".radius");
    part.length = in.Positive(in.Required(shape, "length", shape_key), shape_key + ".length");
  }
  part.X_WP = node["pose"] ? in.Pose(node["pose"], key + ".pose") : Eigen::Isometry3d::Identity();
  return part;
}

PlacingFactor ReadFactor(const SceneReader& in, const YAML::Node& node, const std::string& key) {
  in.ExpectMap(node, key, {"linear", "rotation"});
  if (node.size() != 1) in.Fail(node, key, "needs exactly one of linear, rotation");
  PlacingFactor factor;
  const bool linear = static_cast<bool>(node["linear"]);
  const std::string k = key + (linear ? ".linear" : ".rotation");
  const YAML::Node body = linear ? node["linear"] : node["rotation"];
  factor.kind = linear ? PlacingFactor::Kind::kLinear : PlacingFactor::Kind::kRotation;
  if (linear) {
    in.ExpectMap(body, k, {"axis", "range", "step"});
  } else {
    in.ExpectMap(body, k, {"axis", "point", "range", "step"});
    factor.point = in.Vector3(in.Required(body, "point", k), k + ".point");
  }
  const YAML::Node axis = in.Required(body, "axis", k);
  factor.axis = in.Vector3(axis, k + ".axis");
  if (std::abs(factor.axis.norm() - 1.0) > 1e-9) {
    std::ostringstream m;
    m << "must be a unit vector, got norm " << factor.axis.norm() << "; normalise it";
    in.Fail(axis, k + ".axis", m.str());
  }
  const YAML::Node range = in.Required(body, "range", k);
  const auto bounds = in.Numbers(range, k + ".range", 2);
  factor.lower = bounds[0], factor.upper = bounds[1];
  if (!(factor.lower < factor.upper)) {
    in.Fail(range, k + ".range",
            std::string(factor.lower == factor.upper ? "is empty" : "is reversed") +
                "; give [lower, upper] with lower < upper");
  }
  factor.step = in.Positive(in.Required(body, "step", k), k + ".step");
  return factor;
}

PlacingSet ReadPlacingSet(const SceneReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "placing_set", {"nominal", "factors", "poses"});
  if (node["poses"]) {
    if (node["nominal"] || node["factors"]) {
      in.Fail(node, "placing_set", "give either poses or nominal + factors, not both");
    }
    const YAML::Node poses = node["poses"];
    if (!poses.IsSequence() || poses.size() == 0) {
      in.Fail(poses, "placing_set.poses", "expected a non-empty list of poses");
    }
    std::vector<Eigen::Isometry3d> list;
    for (size_t i = 0; i < poses.size(); ++i) {
      list.push_back(in.Pose(poses[i], "placing_set.poses[" + std::to_string(i) + "]"));
    }
    return PlacingSet::Discrete(std::move(list));
  }
  const Eigen::Isometry3d nominal =
      in.Pose(in.Required(node, "nominal", "placing_set"), "placing_set.nominal");
  const YAML::Node factors = in.Required(node, "factors", "placing_set");
  if (!factors.IsSequence() || factors.size() == 0) {
    in.Fail(factors, "placing_set.factors", "expected a non-empty list of factors");
  }
  std::vector<PlacingFactor> list;
  for (size_t i = 0; i < factors.size(); ++i) {
    list.push_back(ReadFactor(in, factors[i], "placing_set.factors[" + std::to_string(i) + "]"));
  }
  return PlacingSet::Parametrised(nominal, std::move(list));
}

GripperGeometry ReadGripper(const SceneReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "gripper", KeysOf(kGripperFields, {"preset", "palm_size"}));
  GripperGeometry g;
  if (node["preset"]) {
    try {
      g = GripperGeometry::FromPreset(in.String(node["preset"], "gripper.preset"));
    } catch (const std::invalid_argument& e) {
      in.Fail(node["preset"], "gripper.preset", e.what());
    }
  }
  in.ReadLengths(node, "gripper", kGripperFields, &g);
  if (node["palm_size"]) {
    g.palm_size = in.Vector3(node["palm_size"], "gripper.palm_size");
    for (int i = 0; i < 3; ++i) {
      if (!(g.palm_size[i] > 0)) {
        in.Fail(node["palm_size"], "gripper.palm_size", "every side must be positive");
      }
    }
  }
  try {
    g.Validate();
  } catch (const std::invalid_argument& e) {
    in.Fail(node, "gripper", e.what());
  }
  return g;
}

GraspSource ReadGraspSource(const SceneReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "grasps", {"file", "detector", "count", "seed", "friction", "views"});
  GraspSource source;
  if (node["file"]) {
    if (node["detector"] || node["count"] || node["seed"] || node["friction"] || node["views"]) {
      in.Fail(node, "grasps",
              "give either file or detector (with count, seed, friction, views), not both");
    }
    source.file = in.ExistingFile(node["file"], "grasps.file");
    return source;
  }
  if (!node["detector"]) {
    in.Fail(node, "grasps", "needs `file: PATH` or `detector: antipodal | multiview`");
  }
  source.detector = in.String(node["detector"], "grasps.detector");
  if (source.detector != "antipodal" && source.detector != "multiview") {
    in.Fail(node["detector"], "grasps.detector",
            "unknown detector '" + source.detector + "'; use antipodal or multiview");
  }
  if (node["friction"]) source.friction = in.Positive(node["friction"], "grasps.friction");
  if (node["views"]) {
    if (source.detector != "multiview") {
      in.Fail(node["views"], "grasps.views", "applies to `detector: multiview` only");
    }
    source.views = in.Integer(node["views"], "grasps.views", 1, 64);
  }
  if (node["count"]) source.count = in.Integer(node["count"], "grasps.count", 1, 1000000);
  if (node["seed"]) source.seed = in.Seed(node["seed"], "grasps.seed");
  return source;
}

SdfOptions ReadSdf(const SceneReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "sdf", KeysOf(kSdfFields, {}));
  SdfOptions sdf;
  in.ReadLengths(node, "sdf", kSdfFields, &sdf);
  return sdf;
}

}  // namespace

void SdfOptions::Validate() const {
  for (const auto& [name, member] : kSdfFields) {
    const double value = this->*member;
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("sdf.") + name + " must be positive, got " +
                                  std::to_string(value));
    }
  }
}

namespace {

Scene ReadSceneFile(const std::string& path, bool progress) {
  const YAML::Node root = LoadYamlFile(path, "scene");
  const SceneReader in(path, std::filesystem::path(path).parent_path());
  if (!root.IsMap()) {
    throw std::invalid_argument(path +
                                ":1: the scene must be a mapping with object, "
                                "environment, placing_set and grasps");
  }
  in.ExpectMap(
      root, "",
      {"object", "environment", "placing_set", "gripper", "d_safe", "grasps", "sdf", "sensing"});
  Scene scene;
  scene.path = path;
  if (root["sensing"]) scene.sensing = ReadSensing(in, root["sensing"]);
  scene.sensing.progress = scene.sensing.poisson.progress = progress;
  scene.object =
      ReadObject(in, in.Required(root, "object", ""), scene.sensing, &scene.object_sensing);
  const YAML::Node environment = in.Required(root, "environment", "");
  if (!environment.IsSequence() || environment.size() == 0) {
    in.Fail(environment, "environment", "expected a non-empty list of parts");
  }
  SensorData sensed;
  for (size_t i = 0; i < environment.size(); ++i) {
    const std::string key = "environment[" + std::to_string(i) + "]";
    if (IsSensorEntry(environment[i])) {
      ReadSensorEntry(in, environment[i], key, &sensed);
    } else {
      scene.environment.push_back(ReadEnvironmentPart(in, environment[i], key));
    }
  }
  if (!sensed.empty()) {
    SensingReport report;
    try {
      scene.environment.push_back(BuildSensedEnvironment(sensed, scene.sensing, &report));
    } catch (const std::invalid_argument& e) {
      in.Fail(environment, "environment", e.what());
    }
    scene.environment_sensing = report;
  } else if (root["sensing"] && !scene.object.sensed) {
    in.Fail(root["sensing"], "sensing", "applies only to `points:` and `depth:` entries");
  }
  scene.placing_set = ReadPlacingSet(in, in.Required(root, "placing_set", ""));
  if (root["gripper"]) scene.gripper = ReadGripper(in, root["gripper"]);
  if (root["d_safe"]) {
    scene.d_safe = in.Number(root["d_safe"], "d_safe");
    if (scene.d_safe < 0) in.Fail(root["d_safe"], "d_safe", "must be ≥ 0 metres");
  }
  scene.grasps = ReadGraspSource(in, in.Required(root, "grasps", ""));
  if (root["sdf"]) scene.sdf = ReadSdf(in, root["sdf"]);
  return scene;
}

}  // namespace

Scene LoadScene(const std::string& path, bool progress) {
  try {
    return ReadSceneFile(path, progress);
  } catch (const YAML::Exception& e) {
    // The readers check the shapes they expect; this is the backstop for a value of a shape
    // they did not foresee (found by the scene fuzzer: tests/fuzz/regressions/scene/).
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) +
                                ": a value here has the wrong type (yaml-cpp: " + e.msg +
                                "); see README \"Scene files\" for what each key takes");
  }
}

namespace {

void EmitPose(YAML::Emitter& out, const Eigen::Isometry3d& pose) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
  for (int r = 0; r < 4; ++r) {
    out << YAML::BeginSeq;
    for (int c = 0; c < 4; ++c) out << pose.matrix()(r, c);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void EmitVector(YAML::Emitter& out, const Eigen::Vector3d& v) {
  out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

template <typename T>
void EmitLengths(YAML::Emitter& out, const LengthFields<T>& fields, const T& source) {
  for (const auto& [name, member] : fields)
    out << YAML::Key << name << YAML::Value << source.*member;
}

}  // namespace

std::string SceneToYaml(const Scene& scene, const std::string& grasps_file) {
  if (scene.object.sensed) {
    throw std::invalid_argument("a scene with a sensed object cannot be written back as YAML");
  }
  for (const EnvironmentPart& part : scene.environment) {
    if (part.sensed) {
      throw std::invalid_argument(
          "a scene with sensed environment parts cannot be written back "
          "as YAML; keep its sensor file instead");
    }
  }
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  out << YAML::Key << "object" << YAML::Value << YAML::BeginMap;
  if (scene.object.procedural_mug) {
    out << YAML::Key << "procedural" << YAML::Value << YAML::BeginMap << YAML::Key << "type"
        << YAML::Value << "mug";
    EmitLengths(out, kMugFields, *scene.object.procedural_mug);
    out << YAML::EndMap;
  } else {
    out << YAML::Key << "mesh" << YAML::Value << scene.object.mesh_path << YAML::Key << "scale"
        << YAML::Value << scene.object.scale;
  }
  out << YAML::Key << "pose" << YAML::Value;
  EmitPose(out, scene.object.X_WO0);
  const ObjectKind kind = scene.object.kind;
  out << YAML::Key << "kind" << YAML::Value << ToString(kind);
  if (scene.object.mug_frame) {
    const MugFrame& f = *scene.object.mug_frame;
    out << YAML::Key << "mug_frame" << YAML::Value << YAML::BeginMap << YAML::Key << "base"
        << YAML::Value;
    EmitVector(out, f.base);
    out << YAML::Key << "axis" << YAML::Value;
    EmitVector(out, f.axis);
    out << YAML::Key << "height" << YAML::Value << f.height << YAML::Key << "body_radius"
        << YAML::Value << f.body_radius << YAML::EndMap;
  }
  if (kind == ObjectKind::kConnector) {
    out << YAML::Key << "insertion_axis" << YAML::Value;
    EmitVector(out, scene.object.insertion_axis_O);
  }
  out << YAML::EndMap;

  out << YAML::Key << "environment" << YAML::Value << YAML::BeginSeq;
  for (const EnvironmentPart& part : scene.environment) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << part.name;
    switch (part.shape) {
      case EnvironmentPart::Shape::kBox:
        out << YAML::Key << "box" << YAML::Value << YAML::BeginMap << YAML::Key << "size"
            << YAML::Value;
        EmitVector(out, part.size);
        out << YAML::EndMap;
        break;
      case EnvironmentPart::Shape::kSphere:
        out << YAML::Key << "sphere" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
            << "radius" << YAML::Value << part.radius << YAML::EndMap;
        break;
      case EnvironmentPart::Shape::kCylinder:
      case EnvironmentPart::Shape::kCapsule:
        out << YAML::Key
            << (part.shape == EnvironmentPart::Shape::kCylinder ? "cylinder" : "capsule")
            << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "radius" << YAML::Value
            << part.radius << YAML::Key << "length" << YAML::Value << part.length << YAML::EndMap;
        break;
      case EnvironmentPart::Shape::kMesh:
      case EnvironmentPart::Shape::kField:  // sensed, refused above
        out << YAML::Key << "mesh" << YAML::Value << part.mesh_path << YAML::Key << "scale"
            << YAML::Value << part.scale;
        break;
    }
    out << YAML::Key << "pose" << YAML::Value;
    EmitPose(out, part.X_WP);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  const PlacingSet& set = scene.placing_set;
  out << YAML::Key << "placing_set" << YAML::Value << YAML::BeginMap;
  if (set.parametrised()) {
    out << YAML::Key << "nominal" << YAML::Value;
    EmitPose(out, set.nominal());
    out << YAML::Key << "factors" << YAML::Value << YAML::BeginSeq;
    for (const PlacingFactor& f : set.factors()) {
      const bool linear = f.kind == PlacingFactor::Kind::kLinear;
      out << YAML::BeginMap << YAML::Key << (linear ? "linear" : "rotation") << YAML::Value
          << YAML::BeginMap << YAML::Key << "axis" << YAML::Value;
      EmitVector(out, f.axis);
      if (!linear) {
        out << YAML::Key << "point" << YAML::Value;
        EmitVector(out, f.point);
      }
      out << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << f.lower
          << f.upper << YAML::EndSeq << YAML::Key << "step" << YAML::Value << f.step << YAML::EndMap
          << YAML::EndMap;
    }
    out << YAML::EndSeq;
  } else {
    out << YAML::Key << "poses" << YAML::Value << YAML::BeginSeq;
    for (const auto& pose : set.poses()) EmitPose(out, pose);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;

  out << YAML::Key << "gripper" << YAML::Value << YAML::BeginMap << YAML::Key << "preset"
      << YAML::Value << scene.gripper.preset;
  EmitLengths(out, kGripperFields, scene.gripper);
  out << YAML::Key << "palm_size" << YAML::Value;
  EmitVector(out, scene.gripper.palm_size);
  out << YAML::EndMap;
  out << YAML::Key << "d_safe" << YAML::Value << scene.d_safe;
  out << YAML::Key << "grasps" << YAML::Value << YAML::BeginMap;
  if (!grasps_file.empty()) {
    out << YAML::Key << "file" << YAML::Value << grasps_file;
  } else if (!scene.grasps.file.empty()) {
    out << YAML::Key << "file" << YAML::Value << scene.grasps.file;
  } else {
    out << YAML::Key << "detector" << YAML::Value << scene.grasps.detector << YAML::Key << "count"
        << YAML::Value << scene.grasps.count << YAML::Key << "seed" << YAML::Value
        << scene.grasps.seed << YAML::Key << "friction" << YAML::Value << scene.grasps.friction;
    if (scene.grasps.detector == "multiview") {
      out << YAML::Key << "views" << YAML::Value << scene.grasps.views;
    }
  }
  out << YAML::EndMap;
  out << YAML::Key << "sdf" << YAML::Value << YAML::BeginMap;
  EmitLengths(out, kSdfFields, scene.sdf);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace placegrasp
