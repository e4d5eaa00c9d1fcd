#include "core/placement/cell_bound.h"

#include <algorithm>
#include <limits>

namespace placegrasp {

ParameterCell ParameterCell::Whole(const PlacingSet& set) {
  const Eigen::VectorXd lower = set.LowerBounds(), upper = set.UpperBounds();
  return {0.5 * (lower + upper), 0.5 * (upper - lower)};
}

CellReach::CellReach(const PlacingSet& set, const ParameterCell& cell)
    : X_WOc_(set.Pose(cell.centre)) {
  to_nominal_input_ = set.nominal() * X_WOc_.inverse();
  for (int i = 0; i < set.dimension(); ++i) {
    const PlacingFactor& f = set.factors()[i];
    factors_.push_back({f.kind == PlacingFactor::Kind::kRotation, f.axis.normalized(), f.point,
                        cell.half[i], f.Motion(cell.centre[i])});
  }
}

double CellReach::Reach(const Eigen::Vector3d& q_W, double radius) const {
  Eigen::Vector3d w = to_nominal_input_ * q_W;  // N·q_O
  double reach = 0;
  for (const Factor& f : factors_) {
    if (f.rotation) {
      const Eigen::Vector3d r = w - f.point;
      reach += f.half * ((r - r.dot(f.axis) * f.axis).norm() + radius);
    } else {
      reach += f.half;
    }
    w = f.at_centre * w;
  }
  return reach;
}

namespace {

// The term of (K2) for a node and its subtree.
double NodeTerm(const ClearanceChecker& checker, const SampleTree& tree, int index,
                const CellReach& reach, const Eigen::Isometry3d& X_WG) {
  const SampleTree::Node& node = tree.nodes()[index];
  const double r_c = checker.covering_radius();
  const double own =
      checker.NodeBound(node, X_WG) - reach.Reach(X_WG * node.centre, node.radius + r_c);
  double below = std::numeric_limits<double>::infinity();
  if (node.leaf()) {
    for (int i = node.begin; i < node.end; ++i) {
      const Eigen::Vector3d& p = tree.samples()[i];
      below = std::min(below, checker.SampleBound(p, X_WG) - reach.Reach(X_WG * p, r_c));
    }
  } else {
    below = std::min(NodeTerm(checker, tree, node.left, reach, X_WG),
                     NodeTerm(checker, tree, node.right, reach, X_WG));
  }
  return std::max(own, below);
}

}  // namespace

double CellClearanceLowerBound(const ClearanceChecker& checker, const PreparedGripper& gripper,
                               const CellReach& reach, const Eigen::Isometry3d& X_OG) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  if (gripper.tree.nodes().empty()) return kNone;
  const Eigen::Isometry3d X_WG = reach.centre_pose() * X_OG;
  const double bound = NodeTerm(checker, gripper.tree, 0, reach, X_WG);
  if (!(bound > 0) || checker.EnvironmentInside(gripper, X_WG)) return kNone;
  return bound;
}

}  // namespace placegrasp
