#include "core/placement/segment_clearance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/util/invalid_field.h"

namespace placegrasp {

Eigen::Isometry3d GripperSegment::At(double u) const {
  Eigen::Isometry3d X = X_WG;
  X.translation() += u * displacement_W;
  return X;
}

SegmentClearance CheckSegment(const ClearanceChecker& checker, const PreparedGripper& gripper,
                              const GripperSegment& segment, double resolution) {
  RequirePositive(resolution, "resolution");
  if (!segment.X_WG.matrix().allFinite() || !segment.displacement_W.allFinite()) {
    throw std::invalid_argument("a motion segment's pose or displacement is not finite");
  }
  const double length = segment.displacement_W.norm();
  SegmentClearance out;
  // m(s) of bound M, recording the least bound seen. A margin of `need` is all the march can
  // use at s, so the checker stops refining there (Clearance's `enough`).
  const auto margin = [&](double s, double need) {
    const double u = length > 0 ? s / length : 0.0;
    const double bound =
        checker.Clearance(gripper, segment.At(u), &out.queries, checker.d_safe() + need);
    ++out.poses;
    out.clearance = std::min(out.clearance, bound);
    return bound - checker.d_safe();
  };
  const auto refuse = [&](double s) {
    out.blocked_at = length > 0 ? s / length : 0.0;
    return out;
  };
  double s = 0, m = margin(0, length);
  if (m < 0) return refuse(0);
  while (s < length) {
    double gap = std::min(length - s, std::max(2 * m, resolution));
    while (true) {
      // Enough to certify [s, s + gap] and to reach the end from s + gap in one step.
      const double m_next = margin(s + gap, std::max(gap - m, length - s - gap));
      if (m_next < 0) return refuse(s + gap);
      if (m + m_next >= gap) {
        s += gap, m = m_next;
        break;
      }
      if (gap <= resolution) return refuse(s);
      gap = std::max(0.5 * gap, std::min(resolution, gap));
    }
  }
  out.clear = true;
  return out;
}

}  // namespace placegrasp
