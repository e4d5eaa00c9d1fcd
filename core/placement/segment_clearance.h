#pragma once

#include <Eigen/Geometry>
#include <limits>

#include "core/placement/clearance.h"

namespace placegrasp {

/// A straight motion of the gripper: it starts at X_WG and translates by `displacement_W`
/// (world frame) without turning, as the pick approach, the lift, the place leg and the
/// retreat do (DESIGN §9; README "Guarantees: conservative and nominal mode").
struct GripperSegment {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  Eigen::Vector3d displacement_W = Eigen::Vector3d::Zero();
  /// The pose at u ∈ [0, 1] along the segment.
  Eigen::Isometry3d At(double u) const;
};

struct SegmentClearance {
  bool clear = false;
  /// The least clearance bound over the poses evaluated (the checker's Clearance(); in
  /// conservative mode ≤ the exact clearance there). Each pose is refined only as far as the
  /// march needs (its `enough`: d_safe plus what is left of the segment), so a clearance of
  /// more than d_safe + the segment's length is itself only a lower bound.
  double clearance = std::numeric_limits<double>::infinity();
  /// Where a refused check stopped, as u ∈ [0, 1] (NaN when clear): the first evaluated pose
  /// whose bound is under d_safe, or the start of a stretch too close to certify. Only
  /// [0, blocked_at] is certified; an unevaluated pose beyond it may be closer still.
  double blocked_at = std::numeric_limits<double>::quiet_NaN();
  int poses = 0;     ///< poses evaluated
  long queries = 0;  ///< field queries
};

/// Whether the whole segment clears d_safe, certified from finitely many poses.
///
/// Bound M. A pure translation by t moves every gripper point by |t|, and the exact distance d*
/// to the environment is 1-Lipschitz, so the exact clearance φ along the segment satisfies
/// φ(s') ≥ φ(s) − |s' − s| (s the arc length). With B(s) ≤ φ(s) the checker's bound (conservative
/// mode; Bound C of clearance.h) and m(s) = B(s) − d_safe, every pose within m(s) of s clears
/// d_safe. Two evaluated poses s_a < s_b with m(s_a), m(s_b) ≥ 0 and m(s_a) + m(s_b) ≥ s_b − s_a
/// therefore certify [s_a, s_b]. The march starts at s = 0, tries the next pose
/// max(2·m(s), resolution) farther (large steps far from the environment), halves a gap its
/// ends cannot cover, and refuses the segment at a pose with m < 0 or at a gap of `resolution`
/// or less still uncovered (then some pose passes within d_safe + resolution/2 by the bound).
/// So "clear" implies φ ≥ d_safe at every pose of the segment (an environment piece cannot
/// enter the gripper's inside on the way without crossing its surface, which stays clear);
/// the converse holds up to resolution/2 and the bound's own slack. Nominal mode uses its raw
/// values: fast, without the guarantee.
/// @throws std::invalid_argument when resolution is not positive and finite, or the segment's
/// pose or displacement is not finite.
SegmentClearance CheckSegment(const ClearanceChecker& checker, const PreparedGripper& gripper,
                              const GripperSegment& segment, double resolution = 0.001);

}  // namespace placegrasp
