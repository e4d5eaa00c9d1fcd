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

// (K4) over a subtree: some sample's upper bound plus its reach is under the threshold. A
// node's samples lie within its radius ρ of its centre m, so each has U ≥ d* ≥ LowerBound(m) − ρ;
// a node where that reaches the threshold holds none and is skipped. Children nearest the
// environment first, where such a sample is likeliest.
bool SomeSampleBelow(const SignedDistanceField& field, const SampleTree& tree, int index,
                     const CellReach& reach, const Eigen::Isometry3d& X_WG, double threshold) {
  const SampleTree::Node& node = tree.nodes()[index];
  if (field.LowerBound(X_WG * node.centre) - node.radius >= threshold) return false;
  if (node.leaf()) {
    for (int i = node.begin; i < node.end; ++i) {
      const Eigen::Vector3d p_W = X_WG * tree.samples()[i];
      if (field.UpperBound(p_W) + reach.Reach(p_W, 0) < threshold) return true;
    }
    return false;
  }
  const int left = node.left, right = node.right;
  const bool left_first = field.Distance(X_WG * tree.nodes()[left].centre) <=
                          field.Distance(X_WG * tree.nodes()[right].centre);
  return SomeSampleBelow(field, tree, left_first ? left : right, reach, X_WG, threshold) ||
         SomeSampleBelow(field, tree, left_first ? right : left, reach, X_WG, threshold);
}

}  // namespace

bool CellCannotClear(const SignedDistanceField& field, const PreparedGripper& gripper,
                     const CellReach& reach, const Eigen::Isometry3d& X_OG, double threshold) {
  if (gripper.tree.nodes().empty()) return false;
  return SomeSampleBelow(field, gripper.tree, 0, reach, reach.centre_pose() * X_OG, threshold);
}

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
