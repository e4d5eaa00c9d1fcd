#include "core/placement/cell_bound.h"

#include <algorithm>
#include <limits>
#include <utility>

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
  return ReachWith(q_W, radius);
}

double CellReach::MinimumReach(const Eigen::Vector3d& q_W, double radius) const {
  return ReachWith(q_W, -radius);
}

// Σ_linear h_i + Σ_rotation h_i·max(ρ_i(q) + offset, 0).
double CellReach::ReachWith(const Eigen::Vector3d& q_W, double offset) const {
  Eigen::Vector3d w = to_nominal_input_ * q_W;  // N·q_O
  double reach = 0;
  for (const Factor& f : factors_) {
    if (f.rotation) {
      const Eigen::Vector3d r = w - f.point;
      reach += f.half * std::max((r - r.dot(f.axis) * f.axis).norm() + offset, 0.0);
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
// node's samples lie within its radius ρ of its centre m, so each has U ≥ d* ≥ LowerBound(m) − ρ
// (`lower` is LowerBound(m)) and a reach of at least MinimumReach(m, ρ); a node where their sum
// reaches the threshold holds none and is skipped (on a coarse cell the linear factors' half
// widths alone skip most). Children nearest the environment first, where such a sample is
// likeliest.
bool SomeSampleBelow(const SignedDistanceField& field, const SampleTree& tree, int index,
                     double lower, const CellReach& reach, const Eigen::Isometry3d& X_WG,
                     double threshold) {
  const SampleTree::Node& node = tree.nodes()[index];
  const Eigen::Vector3d m_W = X_WG * node.centre;
  if (lower - node.radius + reach.MinimumReach(m_W, node.radius) >= threshold) return false;
  if (node.leaf()) {
    for (int i = node.begin; i < node.end; ++i) {
      const Eigen::Vector3d p_W = X_WG * tree.samples()[i];
      const double upper = field.UpperBound(p_W);  // the reach only adds
      if (upper < threshold && upper + reach.Reach(p_W, 0) < threshold) return true;
    }
    return false;
  }
  double lower_left = field.LowerBound(X_WG * tree.nodes()[node.left].centre);
  double lower_right = field.LowerBound(X_WG * tree.nodes()[node.right].centre);
  int first = node.left, second = node.right;
  if (lower_right < lower_left) std::swap(first, second), std::swap(lower_left, lower_right);
  return SomeSampleBelow(field, tree, first, lower_left, reach, X_WG, threshold) ||
         SomeSampleBelow(field, tree, second, lower_right, reach, X_WG, threshold);
}

}  // namespace

bool CellCannotClear(const SignedDistanceField& field, const PreparedGripper& gripper,
                     const CellReach& reach, const Eigen::Isometry3d& X_OG, double threshold) {
  if (gripper.tree.nodes().empty()) return false;
  const Eigen::Isometry3d X_WG = reach.centre_pose() * X_OG;
  const double lower = field.LowerBound(X_WG * gripper.tree.nodes()[0].centre);
  return SomeSampleBelow(field, gripper.tree, 0, lower, reach, X_WG, threshold);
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
