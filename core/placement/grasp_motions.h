#pragma once

#include <Eigen/Geometry>

#include "core/placement/placing_set.h"
#include "core/placement/segment_clearance.h"

namespace placegrasp {

/// The straight motions around the two poses a grasp is decided at (scene key `motion:`, DESIGN
/// §9): the pick approach back along −z_G from g0, the lift, the placement's last leg into x_f
/// along `place_direction` (object and gripper together) and the retreat back along −z_G after
/// opening by `release`. Trials execute them; the filter certifies them clear unless `check` is
/// false (`motion: none`, the paper's two-pose check).
struct MotionSettings {
  bool check = true;
  double approach = 0.1, lift = 0.05, place_leg = 0.05, retreat = 0.1;  ///< lengths [m]
  Eigen::Vector3d place_direction = -Eigen::Vector3d::UnitZ();          ///< unit, world
  double release = 0.02;  ///< the fingers open this much wider than the grasp to let go [m]
  /// @throws InvalidField naming the length that is negative or not finite, or a
  /// place_direction that is not a unit vector.
  void Validate() const;
};

/// The place leg's direction when the scene states none: the axis of the placing set's first
/// linear factor, as the set gives it, else world −z.
Eigen::Vector3d DefaultPlaceDirection(const PlacingSet& set);

/// The gripper's four straight motions of one grasp and its placement, as the physics trial
/// executes them and MotionChecker decides them:
/// - approach: from the pregrasp `approach` back along −z_G of g0, into g0;
/// - lift: from g0 up (world +z) by `lift`, holding the object;
/// - place leg: the last `place_leg` into g_f along `place_direction`, holding the object;
/// - retreat: from g_f back along −z_G of g_f by `retreat`, the fingers open.
struct GraspMotions {
  GripperSegment approach, lift, place_leg, retreat;
};

GraspMotions MotionsOf(const Eigen::Isometry3d& g0, const Eigen::Isometry3d& g_f,
                       const MotionSettings& motion);

/// The width the fingers open to for the retreat: `release` wider than the grasp, at most the
/// gripper's opening.
double ReleaseWidth(double grasp_width, double max_opening, const MotionSettings& motion);

/// The filter's motion checks: each segment certified by CheckSegment (bound S) against the
/// checker's environment, with the gripper at the grasp's width except on the retreat, where it
/// is open to ReleaseWidth. A segment of length 0 is its one pose.
class MotionChecker {
 public:
  /// `checker` must outlive this (FilterRun holds both).
  /// @throws InvalidField for invalid settings or resolution.
  MotionChecker(const ClearanceChecker& checker, const MotionSettings& settings,
                double resolution = 0.001);

  /// Approach and lift, decided at the pick (g0).
  SegmentClearance Approach(const PreparedGripper& gripper, const Eigen::Isometry3d& g0) const;
  SegmentClearance Lift(const PreparedGripper& gripper, const Eigen::Isometry3d& g0) const;
  /// Place leg and retreat, decided for a placement whose g_f cleared.
  SegmentClearance PlaceLeg(const PreparedGripper& gripper, const Eigen::Isometry3d& g_f) const;
  SegmentClearance Retreat(const PreparedGripper& released, const Eigen::Isometry3d& g_f) const;
  /// The gripper open for the retreat of a grasp of `width`.
  PreparedGripper Released(double width) const;

  const MotionSettings& settings() const { return settings_; }

 private:
  SegmentClearance Check(const PreparedGripper& gripper, const GripperSegment& segment) const;

  const ClearanceChecker& checker_;
  MotionSettings settings_;
  double resolution_;
};

}  // namespace placegrasp
