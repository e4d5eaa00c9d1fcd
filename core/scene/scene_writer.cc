// Scene files (DESIGN §6): writing a scene back in the format ReadScene reads.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "core/scene/scene.h"
#include "core/scene/scene_fields.h"

namespace placegrasp {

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

void EmitTask(YAML::Emitter& out, const TaskSpec& task) {
  out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << ToString(task.type);
  switch (task.type) {
    case TaskSpec::Type::kHanging:
      out << YAML::Key << "support" << YAML::Value << YAML::Flow << task.support;
      break;
    case TaskSpec::Type::kPlacing:
      out << YAML::Key << "region" << YAML::Value << YAML::BeginMap << YAML::Key << "size"
          << YAML::Value;
      EmitVector(out, task.region_size);
      out << YAML::Key << "pose" << YAML::Value;
      EmitPose(out, task.region_pose);
      out << YAML::EndMap;
      break;
    case TaskSpec::Type::kInsertion:
      out << YAML::Key << "entry" << YAML::Value;
      EmitVector(out, task.entry);
      out << YAML::Key << "axis" << YAML::Value;
      EmitVector(out, task.axis);
      out << YAML::Key << "depth" << YAML::Value << task.depth << YAML::Key << "tolerance"
          << YAML::Value << task.tolerance;
      break;
  }
  out << YAML::EndMap;
}

void EmitMotion(YAML::Emitter& out, const MotionSettings& motion) {
  if (!motion.check) {
    out << "none";  // the trials then move by the default lengths
    return;
  }
  out << YAML::BeginMap << YAML::Key << "approach" << YAML::Value << motion.approach << YAML::Key
      << "lift" << YAML::Value << motion.lift << YAML::Key << "place_leg" << YAML::Value
      << motion.place_leg << YAML::Key << "retreat" << YAML::Value << motion.retreat << YAML::Key
      << "release" << YAML::Value << motion.release << YAML::Key << "place_direction"
      << YAML::Value;
  EmitVector(out, motion.place_direction);
  out << YAML::EndMap;
}

void EmitObjectClearance(YAML::Emitter& out, const ObjectClearanceSettings& settings) {
  if (!settings.check) {
    out << "off";
    return;
  }
  out << YAML::BeginMap << YAML::Key << "margin" << YAML::Value << settings.margin << YAML::Key
      << "spacing" << YAML::Value << settings.spacing;
  if (settings.except)
    out << YAML::Key << "except" << YAML::Value << YAML::Flow << *settings.except;
  out << YAML::EndMap;
}

template <typename T>
void EmitLengths(YAML::Emitter& out, const LengthFields<T>& fields, const T& source) {
  for (const auto& [name, member] : fields)
    out << YAML::Key << name << YAML::Value << source.*member;
}

// Paths as absolute ones, so that the written scene reads from any folder.
std::string Absolute(const std::string& path) { return std::filesystem::absolute(path).string(); }

void EmitGripper(YAML::Emitter& out, const GripperGeometry& gripper) {
  out << YAML::Key << "gripper" << YAML::Value << YAML::BeginMap;
  if (gripper.urdf) {
    const UrdfGripperSpec& spec = *gripper.urdf;
    out << YAML::Key << "urdf" << YAML::Value << Absolute(spec.urdf);
    if (!spec.packages.empty()) {
      out << YAML::Key << "packages" << YAML::Value << YAML::BeginMap;
      for (const auto& [name, folder] : spec.packages) {
        out << YAML::Key << name << YAML::Value << Absolute(folder);
      }
      out << YAML::EndMap;
    }
    out << YAML::Key << "tcp" << YAML::Value << YAML::BeginMap << YAML::Key << "link" << YAML::Value
        << spec.tcp_link << YAML::Key << "pose" << YAML::Value;
    EmitPose(out, spec.X_LT);
    out << YAML::EndMap << YAML::Key << "fingers" << YAML::Value << YAML::BeginSeq;
    for (int i = 0; i < 2; ++i) {
      out << YAML::BeginMap << YAML::Key << "link" << YAML::Value
          << (i == 0 ? spec.left_finger : spec.right_finger) << YAML::Key << "pad" << YAML::Value;
      EmitVector(out, i == 0 ? spec.left_pad : spec.right_pad);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::Key << "max_opening" << YAML::Value << gripper.max_opening;
  } else if (gripper.mesh) {
    out << YAML::Key << "meshes" << YAML::Value << YAML::BeginSeq;
    for (const GripperMeshSpec& spec : gripper.mesh_list) {
      out << YAML::BeginMap << YAML::Key << "mesh" << YAML::Value << Absolute(spec.path)
          << YAML::Key << "pose" << YAML::Value;
      EmitPose(out, spec.X_GM);
      out << YAML::Key << "scale" << YAML::Value << spec.scale << YAML::Key << "moves_with"
          << YAML::Value << NameOf(kGripperSideNames, spec.moves_with) << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::Key << "max_opening" << YAML::Value << gripper.max_opening;
  } else {
    out << YAML::Key << "preset" << YAML::Value << gripper.preset;
    EmitLengths(out, kGripperFields, gripper);
    out << YAML::Key << "palm_size" << YAML::Value;
    EmitVector(out, gripper.palm_size);
  }
  out << YAML::EndMap;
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

  EmitGripper(out, scene.gripper);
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
  if (scene.task) {
    out << YAML::Key << "task" << YAML::Value;
    EmitTask(out, *scene.task);
  }
  out << YAML::Key << "motion" << YAML::Value;
  EmitMotion(out, scene.motion);
  out << YAML::Key << "object_clearance" << YAML::Value;
  EmitObjectClearance(out, scene.object_clearance);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}
}  // namespace placegrasp
