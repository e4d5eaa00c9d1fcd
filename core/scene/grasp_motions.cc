#include "core/scene/grasp_motions.h"

namespace placegrasp {
namespace {

// The segment that ends at X_WG after moving by `displacement_W`.
GripperSegment Into(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& displacement_W) {
  GripperSegment segment;
  segment.X_WG = X_WG;
  segment.X_WG.translation() -= displacement_W;
  segment.displacement_W = displacement_W;
  return segment;
}

}  // namespace

GraspMotions MotionsOf(const Eigen::Isometry3d& g0, const Eigen::Isometry3d& g_f,
                       const MotionSettings& motion) {
  GraspMotions out;
  out.approach = Into(g0, motion.approach * g0.linear().col(2));
  out.lift.X_WG = g0;
  out.lift.displacement_W = motion.lift * Eigen::Vector3d::UnitZ();
  out.place_leg = Into(g_f, motion.place_leg * motion.place_direction);
  out.retreat.X_WG = g_f;
  out.retreat.displacement_W = -motion.retreat * g_f.linear().col(2);
  return out;
}

}  // namespace placegrasp
