#include "core/placement/segment_clearance.h"

#include <stdexcept>

#include "core/util/invalid_field.h"

namespace placegrasp {

namespace {

// The gripper at one width, as bound S's body.
class GripperBody {
 public:
  GripperBody(const ClearanceChecker& checker, const PreparedGripper& gripper)
      : checker_(checker), gripper_(gripper) {}
  const SampleTree& tree() const { return gripper_.tree; }
  double threshold() const { return checker_.d_safe(); }
  double NodeBound(const SampleTree::Node& node, const Eigen::Isometry3d& X) const {
    return checker_.NodeBound(node, X);
  }
  double SampleBound(const Eigen::Vector3d& p, const Eigen::Isometry3d& X) const {
    return checker_.SampleBound(p, X);
  }

 private:
  const ClearanceChecker& checker_;
  const PreparedGripper& gripper_;
};

}  // namespace

SegmentClearance CheckSegment(const ClearanceChecker& checker, const PreparedGripper& gripper,
                              const GripperSegment& segment, double resolution) {
  RequirePositive(resolution, "resolution");
  if (!segment.start.matrix().allFinite() || !segment.displacement_W.allFinite()) {
    throw std::invalid_argument("a motion segment's pose or displacement is not finite");
  }
  SegmentClearance out;
  // Part (b) of bound C at the start; a surface clear all along lets no piece in on the way.
  if (checker.EnvironmentInside(gripper, segment.start)) {
    out.blocked_at = 0;
    out.clearance = checker.Clearance(gripper, segment.start, &out.queries);  // the depth inside
    return out;
  }
  const GripperBody body(checker, gripper);
  out.clear = SweptBound<GripperBody>(body, segment, resolution, &out).Clear();
  if (out.clear) out.blocked_at = std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace placegrasp
