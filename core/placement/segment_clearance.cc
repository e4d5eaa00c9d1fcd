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

namespace {

// Bound S over (node, [u0, u1]) pairs, depth first: the lower node bound first, the earlier
// half of an interval first. Stops at the first pair it must refuse.
class SweptCheck {
 public:
  SweptCheck(const ClearanceChecker& checker, const PreparedGripper& gripper,
             const GripperSegment& segment, double resolution, SegmentClearance* out)
      : checker_(checker),
        tree_(gripper.tree),
        segment_(segment),
        length_(segment.displacement_W.norm()),
        resolution_(resolution),
        out_(out) {}

  bool Clear(int node, double u0, double u1) {
    const SampleTree::Node& n = tree_.nodes()[node];
    const double u = 0.5 * (u0 + u1), half = 0.5 * (u1 - u0) * length_;
    const Eigen::Isometry3d X = segment_.At(u);
    ++out_->queries;
    const double bound = checker_.NodeBound(n, X);
    if (bound - half >= checker_.d_safe()) return Certified(bound - half);
    if (n.leaf()) {
      double lowest = std::numeric_limits<double>::infinity();
      for (int i = n.begin; i < n.end; ++i) {
        lowest = std::min(lowest, checker_.SampleBound(tree_.samples()[i], X));
      }
      out_->queries += n.end - n.begin;
      if (lowest < checker_.d_safe()) return Refuse(u, lowest);  // this pose is not clear
      if (lowest - half >= checker_.d_safe()) return Certified(lowest - half);
      if (half <= 0.5 * resolution_) return Refuse(u0, lowest - half);  // too close to certify
      return Clear(node, u0, u) && Clear(node, u, u1);
    }
    // Split the coarser of the two; a stretch down to the resolution is not split further.
    if (n.radius >= half || half <= 0.5 * resolution_) {
      const SampleTree::Node& left = tree_.nodes()[n.left];
      const SampleTree::Node& right = tree_.nodes()[n.right];
      out_->queries += 2;
      const bool left_first = checker_.NodeBound(left, X) <= checker_.NodeBound(right, X);
      const int first = left_first ? n.left : n.right, second = left_first ? n.right : n.left;
      return Clear(first, u0, u1) && Clear(second, u0, u1);
    }
    return Clear(node, u0, u) && Clear(node, u, u1);
  }

 private:
  bool Certified(double bound) {
    out_->clearance = std::min(out_->clearance, bound);
    return true;
  }
  bool Refuse(double u, double bound) {
    out_->blocked_at = u;
    out_->clearance = std::min(out_->clearance, bound);
    return false;
  }

  const ClearanceChecker& checker_;
  const SampleTree& tree_;
  const GripperSegment& segment_;
  double length_, resolution_;
  SegmentClearance* out_;
};

}  // namespace

SegmentClearance CheckSegment(const ClearanceChecker& checker, const PreparedGripper& gripper,
                              const GripperSegment& segment, double resolution) {
  RequirePositive(resolution, "resolution");
  if (!segment.X_WG.matrix().allFinite() || !segment.displacement_W.allFinite()) {
    throw std::invalid_argument("a motion segment's pose or displacement is not finite");
  }
  SegmentClearance out;
  // Part (b) of bound C at the start; a surface clear all along lets no piece in on the way.
  if (checker.EnvironmentInside(gripper, segment.X_WG)) {
    out.blocked_at = 0;
    out.clearance = checker.Clearance(gripper, segment.X_WG, &out.queries);  // the depth inside
    return out;
  }
  out.clear = gripper.tree.nodes().empty() ||
              SweptCheck(checker, gripper, segment, resolution, &out).Clear(0, 0.0, 1.0);
  if (out.clear) out.blocked_at = std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace placegrasp
