#pragma once

#include <string>

#include "core/scene/scene.h"
#include "sim/physics_model.h"

namespace placegrasp {

/// The verdict on the settled object, from what a robot would see and nothing of the placing
/// set (DESIGN §9):
/// - every task: the object clear of the gripper and at rest (below 2 cm/s and 0.2 rad/s);
/// - hanging: touching one of the `support` parts and no other part (off the table), some
///   contact with the support above the object's centre of mass (borne from above: the peg
///   through the handle, though the body may lean on the post; not the mug resting on top of a
///   support);
/// - placing: every corner of the object's box pieces inside the region (to within 1 mm);
/// - insertion: the tip (the object's origin) `depth` or more past the entry along the axis and
///   within `tolerance` of the axis line, the object's insertion axis within 10° of it.
struct TaskVerdict {
  bool success = false;
  std::string reason;  ///< "ok", or what failed ("fell", "not at rest", "jammed", ...)
};

/// At rest: below 2 cm/s and 0.2 rad/s.
bool AtRest(const PhysicsState& state);

TaskVerdict JudgeTask(const TaskSpec& task, const Scene& scene, const PhysicsModel& model,
                      const PhysicsState& state);

}  // namespace placegrasp
