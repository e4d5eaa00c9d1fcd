// Scene files (DESIGN §6): reading with full validation. Sensor entries are read here and
// built into fields by BuildSensedParts (sensed_parts.cc), a separate step.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_report.h"
#include "core/geometry/procedural_meshes.h"
#include "core/grasps/urdf_gripper.h"
#include "core/io/yaml_reader.h"
#include "core/placement/clearance.h"
#include "core/scene/scene.h"
#include "core/scene/scene_fields.h"
#include "core/scene/sensor_entries.h"
#include "core/scene/task_entries.h"
#include "core/util/invalid_field.h"

namespace placegrasp {
namespace {

// "FILE:LINE: KEY", where the sensor entries of KEY were given, for errors of the build step.
std::string Where(const YamlReader& in, const YAML::Node& node, const std::string& key) {
  return in.file() + ":" + std::to_string(node.Mark().line + 1) + ": " + key;
}

TriangleMesh ReadMesh(const YamlReader& in, const YAML::Node& mesh_node,
                      const YAML::Node& scale_node, double* scale, MeshRole role,
                      const std::string& key) {
  const std::string path = in.ExistingFile(mesh_node, key + ".mesh");
  *scale = scale_node ? in.Positive(scale_node, key + ".scale") : 1.0;
  TriangleMesh mesh;
  try {
    mesh = LoadMesh(path).Scaled(*scale);
    CheckMeshPlausible(AnalyseMesh(mesh), role, "mesh '" + path + "'");
  } catch (const std::invalid_argument& e) {
    in.Fail(mesh_node, key + ".mesh", e.what());
  }
  return mesh;
}

MugParameters ReadMug(const YamlReader& in, const YAML::Node& node, const std::string& key) {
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

SceneObject ReadObject(const YamlReader& in, const YAML::Node& node) {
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
    SensorData& data = object.sensors;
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
    data.origin = Where(in, node, "object");
    object.sensed = true;
  } else if (node["procedural"]) {
    if (node["scale"]) in.Fail(node["scale"], "object.scale", "applies to meshes only");
    object.procedural_mug = ReadMug(in, node["procedural"], "object.procedural");
    object.mesh_O = MugMesh(*object.procedural_mug);
  } else if (node["mesh"]) {
    object.mesh_O =
        ReadMesh(in, node["mesh"], node["scale"], &object.scale, MeshRole::kObject, "object");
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

EnvironmentPart ReadEnvironmentPart(const YamlReader& in, const YAML::Node& node,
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
    part.mesh = ReadMesh(in, node["mesh"], node["scale"], &part.scale, MeshRole::kEnvironment, key);
    part.mesh_path = node["mesh"].Scalar();
  } else if (node["box"]) {
    part.shape = EnvironmentPart::Shape::kBox;
    in.ExpectMap(node["box"], key + ".box", {"size"});
    part.size = in.Sides(in.Required(node["box"], "size", key + ".box"), key + ".box.size");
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

PlacingFactor ReadFactor(const YamlReader& in, const YAML::Node& node, const std::string& key) {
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
  const YAML::Node step = in.Required(body, "step", k);
  factor.step = in.Number(step, k + ".step");
  try {
    CheckStep(factor.step, "step");
  } catch (const InvalidField& e) {
    in.Fail(step, k + ".step", e.problem());
  }
  return factor;
}

PlacingSet ReadPlacingSet(const YamlReader& in, const YAML::Node& node) {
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

GripperSide ReadSide(const YamlReader& in, const YAML::Node& node, const std::string& key) {
  const std::string side = in.String(node, key);
  if (const std::optional<GripperSide> value = FindValue(kGripperSideNames, side)) return *value;
  in.Fail(node, key, "is '" + side + "'; use palm, left (the +y jaw) or right");
}

// gripper: {urdf: FILE, packages: {NAME: DIR}, tcp: {link, pose}, fingers: [{link, pad}, ×2],
// max_opening} or {meshes: [{mesh, pose, scale, moves_with}], max_opening}.
GripperGeometry ReadMeshGripper(const YamlReader& in, const YAML::Node& node) {
  std::shared_ptr<const MeshGripper> mesh;
  if (node["urdf"]) {
    in.ExpectMap(node, "gripper", {"urdf", "packages", "tcp", "fingers", "max_opening"});
    UrdfGripperSpec spec;
    spec.urdf = in.ExistingFile(node["urdf"], "gripper.urdf");
    if (const YAML::Node packages = node["packages"]) {
      if (!packages.IsMap()) {
        in.Fail(packages, "gripper.packages", "expected a mapping {PACKAGE: FOLDER, ...}");
      }
      for (const auto& entry : packages) {
        const std::string name = entry.first.Scalar();
        spec.packages[name] = in.ExistingFolder(entry.second, "gripper.packages." + name);
      }
    }
    const YAML::Node tcp = in.Required(node, "tcp", "gripper");
    in.ExpectMap(tcp, "gripper.tcp", {"link", "pose"});
    spec.tcp_link = in.String(in.Required(tcp, "link", "gripper.tcp"), "gripper.tcp.link");
    if (tcp["pose"]) spec.X_LT = in.Pose(tcp["pose"], "gripper.tcp.pose");
    const YAML::Node fingers = in.Required(node, "fingers", "gripper");
    if (!fingers.IsSequence() || fingers.size() != 2) {
      in.Fail(fingers, "gripper.fingers",
              "expected the two fingers, the +y one first: [{link: LEFT, pad: [x, y, z]}, "
              "{link: RIGHT, pad: [x, y, z]}]");
    }
    for (int i = 0; i < 2; ++i) {
      const std::string key = "gripper.fingers[" + std::to_string(i) + "]";
      in.ExpectMap(fingers[i], key, {"link", "pad"});
      (i == 0 ? spec.left_finger : spec.right_finger) =
          in.String(in.Required(fingers[i], "link", key), key + ".link");
      (i == 0 ? spec.left_pad : spec.right_pad) =
          in.Vector3(in.Required(fingers[i], "pad", key), key + ".pad");
    }
    if (node["max_opening"]) {
      spec.max_opening = in.Positive(node["max_opening"], "gripper.max_opening");
    }
    try {
      mesh = std::make_shared<MeshGripper>(ReadUrdfGripper(spec));
    } catch (const UrdfGripperError& e) {
      // The key at fault: a link the URDF lacks, a max_opening it cannot reach, or the URDF.
      const std::map<std::string, YAML::Node> keys = {{"tcp.link", tcp["link"]},
                                                      {"fingers[0].link", fingers[0]["link"]},
                                                      {"fingers[1].link", fingers[1]["link"]},
                                                      {"max_opening", node["max_opening"]}};
      const auto key = keys.find(e.field());
      if (key == keys.end()) in.Fail(node["urdf"], "gripper.urdf", e.what());
      in.Fail(key->second, "gripper." + e.field(), e.what());
    } catch (const std::invalid_argument& e) {
      in.Fail(node["urdf"], "gripper.urdf", e.what());
    }
    return GripperGeometry::FromMeshes(mesh, spec, {});
  }
  in.ExpectMap(node, "gripper", {"meshes", "max_opening"});
  const YAML::Node meshes = node["meshes"];
  if (!meshes.IsSequence() || meshes.size() == 0) {
    in.Fail(meshes, "gripper.meshes",
            "expected a non-empty list of {mesh: FILE, pose: POSE, scale: S, moves_with: "
            "palm|left|right}");
  }
  std::vector<GripperMeshSpec> list;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const std::string key = "gripper.meshes[" + std::to_string(i) + "]";
    in.ExpectMap(meshes[i], key, {"mesh", "pose", "scale", "moves_with"});
    GripperMeshSpec spec;
    spec.path = in.ExistingFile(in.Required(meshes[i], "mesh", key), key + ".mesh");
    if (meshes[i]["pose"]) spec.X_GM = in.Pose(meshes[i]["pose"], key + ".pose");
    if (meshes[i]["scale"]) spec.scale = in.Positive(meshes[i]["scale"], key + ".scale");
    spec.moves_with = ReadSide(in, in.Required(meshes[i], "moves_with", key), key + ".moves_with");
    list.push_back(spec);
  }
  const double max_opening =
      in.Positive(in.Required(node, "max_opening", "gripper"), "gripper.max_opening");
  try {
    mesh = std::make_shared<MeshGripper>(MeshListGripper(list, max_opening));
  } catch (const std::invalid_argument& e) {
    in.Fail(meshes, "gripper.meshes", e.what());
  }
  return GripperGeometry::FromMeshes(mesh, std::nullopt, list);
}

GripperGeometry ReadGripper(const YamlReader& in, const YAML::Node& node) {
  if (node.IsMap() && (node["urdf"] || node["meshes"])) return ReadMeshGripper(in, node);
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
    g.palm_size = in.Sides(node["palm_size"], "gripper.palm_size");
  }
  try {
    g.Validate();
  } catch (const std::invalid_argument& e) {
    in.Fail(node, "gripper", e.what());
  }
  return g;
}

GraspSource ReadGraspSource(const YamlReader& in, const YAML::Node& node) {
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

SdfOptions ReadSdf(const YamlReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "sdf", KeysOf(kSdfFields, {}));
  SdfOptions sdf;
  in.ReadLengths(node, "sdf", kSdfFields, &sdf);
  return sdf;
}

Scene ReadSceneFile(const YamlReader& in) {
  const std::string& path = in.file();
  const YAML::Node& root = in.root();
  if (!root.IsMap()) {
    throw std::invalid_argument(path +
                                ":1: the scene must be a mapping with object, "
                                "environment, placing_set and grasps");
  }
  if (root["experiment"]) {
    in.Fail(root["experiment"], "experiment",
            "this is an experiment config, not a scene; run it with `placegrasp experiment " +
                path + " --out DIR`");
  }
  in.ExpectMap(root, "",
               {"object", "environment", "placing_set", "gripper", "d_safe", "grasps", "sdf",
                "sensing", "task", "motion", "object_clearance"});
  Scene scene;
  scene.path = path;
  if (root["sensing"]) scene.sensing = ReadSensing(in, root["sensing"]);
  scene.object = ReadObject(in, in.Required(root, "object", ""));
  const YAML::Node environment = in.Required(root, "environment", "");
  if (!environment.IsSequence() || environment.size() == 0) {
    in.Fail(environment, "environment", "expected a non-empty list of parts");
  }
  SensorData& sensed = scene.environment_sensors;
  for (size_t i = 0; i < environment.size(); ++i) {
    const std::string key = "environment[" + std::to_string(i) + "]";
    if (IsSensorEntry(environment[i])) {
      ReadSensorEntry(in, environment[i], key, &sensed);
      continue;
    }
    EnvironmentPart part = ReadEnvironmentPart(in, environment[i], key);
    for (const EnvironmentPart& earlier : scene.environment) {
      if (earlier.name == part.name) {  // a task's support, an except list name parts
        in.Fail(environment[i], key + ".name",
                "'" + part.name + "' names an earlier part too; give each part its own name");
      }
    }
    scene.environment.push_back(std::move(part));
  }
  if (!sensed.empty()) {
    sensed.origin = Where(in, environment, "environment");
  } else if (root["sensing"] && !scene.object.sensed) {
    in.Fail(root["sensing"], "sensing", "applies only to `points:` and `depth:` entries");
  }
  scene.placing_set = ReadPlacingSet(in, in.Required(root, "placing_set", ""));
  if (root["gripper"]) scene.gripper = ReadGripper(in, root["gripper"]);
  if (root["d_safe"]) {
    scene.d_safe = in.Number(root["d_safe"], "d_safe");
    try {
      CheckDSafe(scene.d_safe);
    } catch (const InvalidField& e) {
      in.Fail(root["d_safe"], "d_safe", e.problem());
    }
  }
  scene.grasps = ReadGraspSource(in, in.Required(root, "grasps", ""));
  if (root["sdf"]) scene.sdf = ReadSdf(in, root["sdf"]);
  if (root["task"]) scene.task = ReadTask(in, root["task"]);
  scene.motion.place_direction = DefaultPlaceDirection(scene.placing_set);
  if (root["motion"]) {
    scene.motion = ReadMotion(in, root["motion"], scene.motion.place_direction);
  }
  if (root["object_clearance"]) {
    std::vector<std::string> parts;
    for (const EnvironmentPart& part : scene.environment) parts.push_back(part.name);
    scene.object_clearance = ReadObjectClearance(in, root["object_clearance"], parts);
  }
  return scene;
}

}  // namespace

void SdfOptions::Validate() const {
  for (const auto& [name, member] : kSdfFields) {
    RequirePositive(this->*member, std::string("sdf.") + name);
  }
}

Scene ReadScene(const std::string& path) {
  const YamlReader in(path, "scene");
  return in.Guarded("Scene files", [](const YamlReader& reader) { return ReadSceneFile(reader); });
}

GripperGeometry ReadGripperFile(const std::string& path) {
  const YamlReader in(path, "gripper");
  GripperGeometry gripper = in.Guarded("Grippers from URDF and meshes", [](const YamlReader& r) {
    r.ExpectMap(r.root(), "", {"gripper"});
    return ReadGripper(r, r.Required(r.root(), "gripper", ""));
  });
  gripper.file = std::filesystem::absolute(path).string();
  return gripper;
}

Scene LoadScene(const std::string& path, bool progress) {
  Scene scene = ReadScene(path);
  BuildSensedParts(&scene, progress);
  return scene;
}

}  // namespace placegrasp
