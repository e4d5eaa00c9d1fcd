#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "core/grasps/sample_tree.h"

namespace placegrasp {

/// A straight translation of a rigid body: it starts at `start` and moves by `displacement_W`
/// (world frame) without turning, as the pick approach, the lift, the place leg and the retreat
/// do (DESIGN §9).
struct StraightMotion {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Vector3d displacement_W = Eigen::Vector3d::Zero();
  /// The motion that ends at `end` after moving by `displacement_W`.
  static StraightMotion Ending(const Eigen::Isometry3d& end,
                               const Eigen::Vector3d& displacement_W) {
    StraightMotion motion{end, displacement_W};
    motion.start.translation() -= displacement_W;
    return motion;
  }
  /// The pose at u ∈ [0, 1] along the motion.
  Eigen::Isometry3d At(double u) const {
    Eigen::Isometry3d X = start;
    X.translation() += u * displacement_W;
    return X;
  }
};

struct SegmentClearance {
  bool clear = false;
  /// A lower bound of the clearance along the whole segment when clear (the least of the
  /// certificates below, each ≥ the threshold); when refused, the bound that refused it.
  double clearance = std::numeric_limits<double>::infinity();
  /// Where a refused check stopped, as u ∈ [0, 1] (NaN when clear): a pose whose bound is under
  /// the threshold, or the start of a stretch too close to certify at `resolution`. The check
  /// stops there, so other stretches may be blocked too.
  double blocked_at = std::numeric_limits<double>::quiet_NaN();
  long queries = 0;  ///< field queries
};

/// Bound S's recursion (segment_clearance.h states the bound) over any body whose surface
/// samples sit in a SampleTree. `Body` provides tree(), threshold(), NodeBound(node, X) and
/// SampleBound(p, X): lower bounds of the exact clearance of the points a node or a sample
/// covers at pose X. Depth first over (node, [u0, u1]) pairs, the lower node bound first, the
/// earlier half of a stretch first; stops at the first pair it must refuse.
template <class Body>
class SweptBound {
 public:
  SweptBound(const Body& body, const StraightMotion& motion, double resolution,
             SegmentClearance* out)
      : body_(body),
        tree_(body.tree()),
        motion_(motion),
        length_(motion.displacement_W.norm()),
        resolution_(resolution),
        out_(out) {}

  /// Certifies the whole tree over the whole motion.
  bool Clear() { return tree_.nodes().empty() || Clear(0, 0.0, 1.0); }

 private:
  bool Clear(int node, double u0, double u1) {
    const SampleTree::Node& n = tree_.nodes()[node];
    const double u = 0.5 * (u0 + u1), half = 0.5 * (u1 - u0) * length_;
    const double threshold = body_.threshold();
    const Eigen::Isometry3d X = motion_.At(u);
    ++out_->queries;
    const double bound = body_.NodeBound(n, X);
    if (bound - half >= threshold) return Certified(bound - half);
    if (n.leaf()) {
      double lowest = std::numeric_limits<double>::infinity();
      for (int i = n.begin; i < n.end; ++i) {
        lowest = std::min(lowest, body_.SampleBound(tree_.samples()[i], X));
      }
      out_->queries += n.end - n.begin;
      if (lowest < threshold) return Refuse(u, lowest);  // this pose is not clear
      if (lowest - half >= threshold) return Certified(lowest - half);
      if (half <= 0.5 * resolution_) return Refuse(u0, lowest - half);  // too close to certify
      return Clear(node, u0, u) && Clear(node, u, u1);
    }
    // Split the coarser of the two; a stretch down to the resolution is not split further.
    if (n.radius >= half || half <= 0.5 * resolution_) {
      out_->queries += 2;
      const bool left_first =
          body_.NodeBound(tree_.nodes()[n.left], X) <= body_.NodeBound(tree_.nodes()[n.right], X);
      const int first = left_first ? n.left : n.right, second = left_first ? n.right : n.left;
      return Clear(first, u0, u1) && Clear(second, u0, u1);
    }
    return Clear(node, u0, u) && Clear(node, u, u1);
  }

  bool Certified(double bound) {
    out_->clearance = std::min(out_->clearance, bound);
    return true;
  }
  bool Refuse(double u, double bound) {
    out_->blocked_at = u;
    out_->clearance = std::min(out_->clearance, bound);
    return false;
  }

  const Body& body_;
  const SampleTree& tree_;
  const StraightMotion& motion_;
  double length_, resolution_;
  SegmentClearance* out_;
};

}  // namespace placegrasp
