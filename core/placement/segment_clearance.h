#pragma once

#include <Eigen/Geometry>

#include "core/placement/clearance.h"
#include "core/placement/swept_bound.h"

namespace placegrasp {

/// A straight motion of the gripper (DESIGN §9; README "Guarantees: conservative and nominal
/// mode").
using GripperSegment = StraightMotion;

/// Whether the whole segment clears d_safe, certified by finitely many field queries.
///
/// Bound S (swept). A pure translation moves every gripper point by the distance travelled, so
/// over the stretch u ∈ [u0, u1] of a segment of length ℓ each point stays within
/// h = (u1 − u0)·ℓ/2 of where it is at the stretch's middle pose X_m, and the exact distance d*
/// is 1-Lipschitz: for a node of the gripper's sample tree, L(node, X_m) − h (L of bound H,
/// clearance.h) is a lower bound of the clearance of every point the node covers at every pose
/// of the stretch; likewise min over a leaf's samples of (f − ErrorBound) − r_c − h. The check
/// certifies the root over [0, 1] and, where a pair's bound falls short of d_safe, splits the
/// coarser of the two (the node into its children when its radius is at least h, else the
/// stretch into halves), so only the nodes near the environment are refined, and only along
/// the stretches where they are near it. It refuses at a leaf whose samples at the middle pose
/// are under d_safe (that pose is not clear), or whose stretch is down to `resolution` and still
/// short of d_safe (then some pose passes within d_safe + resolution/2 by the bound). At the
/// start it checks part (b) of bound C: no environment piece inside the gripper; a gripper
/// surface that stays clear lets no piece in on the way. So "clear" implies φ ≥ d_safe at every
/// pose of the segment in conservative mode; the converse holds up to resolution/2 and the
/// bound's own slack. Nominal mode uses its raw values: fast, without the guarantee.
/// @throws std::invalid_argument when resolution is not positive and finite, or the segment's
/// pose or displacement is not finite.
SegmentClearance CheckSegment(const ClearanceChecker& checker, const PreparedGripper& gripper,
                              const GripperSegment& segment, double resolution = 0.001);

}  // namespace placegrasp
