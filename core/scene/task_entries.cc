#include "core/scene/task_entries.h"

#include <algorithm>

namespace placegrasp {
TaskSpec ReadTask(const YamlReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "task", {"type", "support", "region", "entry", "axis", "depth", "tolerance"});
  TaskSpec task;
  const YAML::Node type = in.Required(node, "type", "task");
  const std::string name = in.String(type, "task.type");
  const std::optional<TaskSpec::Type> found = FindValue(kTaskTypeNames, name);
  if (!found) {
    in.Fail(type, "task.type", "unknown task '" + name + "'; use " + NameList(kTaskTypeNames));
  }
  task.type = *found;
  const auto only_for = [&](const char* key, TaskSpec::Type owner) {
    if (node[key] && task.type != owner) {
      in.Fail(node[key], std::string("task.") + key,
              std::string("applies to `type: ") + ToString(owner) + "` only");
    }
  };
  only_for("support", TaskSpec::Type::kHanging);
  only_for("region", TaskSpec::Type::kPlacing);
  for (const char* key : {"entry", "axis", "depth", "tolerance"}) {
    only_for(key, TaskSpec::Type::kInsertion);
  }
  switch (task.type) {
    case TaskSpec::Type::kHanging: {
      const YAML::Node support = in.Required(node, "support", "task");
      task.support = support.IsScalar()
                         ? std::vector<std::string>{in.String(support, "task.support")}
                         : in.StringList(support, "task.support");
      break;
    }
    case TaskSpec::Type::kPlacing: {
      const YAML::Node region = in.Required(node, "region", "task");
      in.ExpectMap(region, "task.region", {"size", "pose"});
      task.region_size = in.Sides(in.Required(region, "size", "task.region"), "task.region.size");
      task.region_pose = in.Pose(in.Required(region, "pose", "task.region"), "task.region.pose");
      break;
    }
    case TaskSpec::Type::kInsertion:
      task.entry = in.Vector3(in.Required(node, "entry", "task"), "task.entry");
      task.axis = in.Direction(in.Required(node, "axis", "task"), "task.axis");
      task.depth = in.Positive(in.Required(node, "depth", "task"), "task.depth");
      task.tolerance = in.Positive(in.Required(node, "tolerance", "task"), "task.tolerance");
      break;
  }
  return task;
}

MotionSettings ReadMotion(const YamlReader& in, const YAML::Node& node,
                          const Eigen::Vector3d& default_direction) {
  MotionSettings motion;
  motion.place_direction = default_direction;
  if (node.IsScalar()) {
    if (node.as<std::string>() != "none") {
      in.Fail(node, "motion", "must be `none` (the two-pose check) or a map of the motions");
    }
    motion.check = false;
    return motion;
  }
  in.ExpectMap(node, "motion",
               {"approach", "lift", "place_leg", "retreat", "place_direction", "release"});
  const LengthFields<MotionSettings> lengths = {{"approach", &MotionSettings::approach},
                                                {"lift", &MotionSettings::lift},
                                                {"place_leg", &MotionSettings::place_leg},
                                                {"retreat", &MotionSettings::retreat},
                                                {"release", &MotionSettings::release}};
  in.ReadLengths(node, "motion", lengths, &motion);
  if (node["place_direction"]) {
    motion.place_direction = in.Direction(node["place_direction"], "motion.place_direction");
  }
  return motion;
}

ObjectClearanceSettings ReadObjectClearance(const YamlReader& in, const YAML::Node& node,
                                            const std::vector<std::string>& part_names) {
  ObjectClearanceSettings settings;
  if (node.IsScalar()) {
    if (node.as<std::string>() != "off") {
      in.Fail(node, "object_clearance", "must be `off` or a map {margin, spacing, except}");
    }
    return settings;
  }
  in.ExpectMap(node, "object_clearance", {"margin", "spacing", "except"});
  settings.check = true;
  if (node["margin"]) settings.margin = in.NonNegative(node["margin"], "object_clearance.margin");
  if (node["spacing"]) settings.spacing = in.Positive(node["spacing"], "object_clearance.spacing");
  const YAML::Node except = node["except"];
  if (!except) return settings;
  settings.except = except.IsScalar()
                        ? std::vector<std::string>{in.String(except, "object_clearance.except")}
                        : in.StringList(except, "object_clearance.except");
  for (const std::string& name : *settings.except) {
    if (std::find(part_names.begin(), part_names.end(), name) == part_names.end()) {
      std::string known;
      for (const std::string& part : part_names) known += (known.empty() ? "" : ", ") + part;
      in.Fail(except, "object_clearance.except",
              "no environment part is named '" + name + "'; the parts are: " + known);
    }
  }
  return settings;
}

}  // namespace placegrasp
