#include "core/placement/grasp_motions.h"

#include <algorithm>
#include <cmath>

#include "core/util/invalid_field.h"

namespace placegrasp {

void MotionSettings::Validate() const {
  const std::pair<const char*, double> lengths[] = {{"approach", approach},
                                                    {"lift", lift},
                                                    {"place_leg", place_leg},
                                                    {"retreat", retreat},
                                                    {"release", release}};
  for (const auto& [name, value] : lengths) {
    RequireNonNegativeLength(value, std::string("motion.") + name);
  }
  if (!place_direction.allFinite() || std::abs(place_direction.norm() - 1) > 1e-6) {
    throw InvalidField("motion.place_direction", "must be a unit vector");
  }
}

Eigen::Vector3d DefaultPlaceDirection(const PlacingSet& set) {
  for (const PlacingFactor& factor : set.factors()) {
    if (factor.kind == PlacingFactor::Kind::kLinear) return factor.axis;
  }
  return -Eigen::Vector3d::UnitZ();
}

GraspMotions MotionsOf(const Eigen::Isometry3d& g0, const Eigen::Isometry3d& g_f,
                       const MotionSettings& motion) {
  GraspMotions out;
  out.approach = GripperSegment::Ending(g0, motion.approach * g0.linear().col(2));
  out.lift.start = g0;
  out.lift.displacement_W = motion.lift * Eigen::Vector3d::UnitZ();
  out.place_leg = GripperSegment::Ending(g_f, motion.place_leg * motion.place_direction);
  out.retreat.start = g_f;
  out.retreat.displacement_W = -motion.retreat * g_f.linear().col(2);
  return out;
}

double ReleaseWidth(double grasp_width, double max_opening, const MotionSettings& motion) {
  return std::min(max_opening, grasp_width + motion.release);
}

MotionChecker::MotionChecker(const ClearanceChecker& checker, const MotionSettings& settings,
                             double resolution)
    : checker_(checker), settings_(settings), resolution_(resolution) {
  settings_.Validate();
  RequirePositive(resolution, "motion_resolution");
}

SegmentClearance MotionChecker::Check(const PreparedGripper& gripper,
                                      const GripperSegment& segment) const {
  return CheckSegment(checker_, gripper, segment, resolution_);
}

SegmentClearance MotionChecker::Approach(const PreparedGripper& gripper,
                                         const Eigen::Isometry3d& g0) const {
  return Check(gripper, MotionsOf(g0, g0, settings_).approach);
}

SegmentClearance MotionChecker::Lift(const PreparedGripper& gripper,
                                     const Eigen::Isometry3d& g0) const {
  return Check(gripper, MotionsOf(g0, g0, settings_).lift);
}

SegmentClearance MotionChecker::PlaceLeg(const PreparedGripper& gripper,
                                         const Eigen::Isometry3d& g_f) const {
  return Check(gripper, MotionsOf(g_f, g_f, settings_).place_leg);
}

SegmentClearance MotionChecker::Retreat(const PreparedGripper& released,
                                        const Eigen::Isometry3d& g_f) const {
  return Check(released, MotionsOf(g_f, g_f, settings_).retreat);
}

PreparedGripper MotionChecker::Released(double width) const {
  return checker_.Prepare(
      ReleaseWidth(width, checker_.gripper().geometry().max_opening, settings_));
}

}  // namespace placegrasp
