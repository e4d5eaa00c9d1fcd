#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/placement/grasp_motions.h"  // MotionSettings, the scene's `motion:`
#include "core/util/enum_names.h"

namespace placegrasp {

/// What the task asks of the placed object, judged on the settled object by a physics trial
/// (sim/, DESIGN §9), never by the placing set. Scene key `task:` (README "Scene file").
struct TaskSpec {
  enum class Type { kHanging, kPlacing, kInsertion };
  Type type = Type::kHanging;
  /// hanging: the parts that bear the object (`support:`, one name or a list).
  std::vector<std::string> support;
  /// placing: the target compartment, a box of `region_size` at `region_pose` (world).
  Eigen::Vector3d region_size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d region_pose = Eigen::Isometry3d::Identity();
  /// insertion: the socket's mouth (`entry`, world), the unit insertion direction (`axis`), how
  /// deep the object's tip (its frame's origin) must go past the mouth and how far off the axis
  /// it may end.
  Eigen::Vector3d entry = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = -Eigen::Vector3d::UnitZ();
  double depth = 0, tolerance = 0;
};
inline constexpr EnumName<TaskSpec::Type> kTaskTypeNames[] = {
    {TaskSpec::Type::kHanging, "hanging"},
    {TaskSpec::Type::kPlacing, "placing"},
    {TaskSpec::Type::kInsertion, "insertion"}};
inline const char* ToString(TaskSpec::Type type) { return NameOf(kTaskTypeNames, type); }

}  // namespace placegrasp
