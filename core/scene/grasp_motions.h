#pragma once

#include "core/placement/segment_clearance.h"
#include "core/scene/task_spec.h"

namespace placegrasp {

/// The gripper's four straight motions of one grasp and its placement (DESIGN §9), as the
/// physics trial executes them and the motion checks decide them (segment_clearance.h):
/// - approach: from the pregrasp `approach` back along −z_G of g0, into g0;
/// - lift: from g0 up (world +z) by `lift`, holding the object;
/// - place leg: the last `place_leg` into g_f along `place_direction`, holding the object;
/// - retreat: from g_f back along −z_G of g_f by `retreat`, the fingers open.
struct GraspMotions {
  GripperSegment approach, lift, place_leg, retreat;
};

GraspMotions MotionsOf(const Eigen::Isometry3d& g0, const Eigen::Isometry3d& g_f,
                       const MotionSettings& motion);

}  // namespace placegrasp
