#include "core/placement/clearance.h"

#include <limits>

#include "core/sdf/grid_sdf.h"
#include "core/util/invalid_field.h"

namespace placegrasp {

void CheckDSafe(double d_safe) {
  RequireNonNegativeLength(d_safe, "d_safe");
  if (d_safe > kMaxDSafe) {
    throw InvalidField("d_safe", "is " + FormatNumber(d_safe) + " m, more than the " +
                                     FormatNumber(kMaxDSafe) +
                                     " m any gripper clearance needs; d_safe is in metres (5 mm "
                                     "is 0.005)");
  }
}

ClearanceChecker::ClearanceChecker(std::shared_ptr<const SignedDistanceField> field,
                                   std::vector<Eigen::Vector3d> environment_points,
                                   const GripperModel& gripper, ClearanceMode mode, double d_safe)
    : field_(std::move(field)),
      grid_(dynamic_cast<const GridSdf*>(field_.get())),
      environment_points_(std::move(environment_points)),
      gripper_(gripper),
      mode_(mode),
      d_safe_(d_safe),
      covering_radius_(mode == ClearanceMode::kConservative ? gripper.CoveringRadius() : 0.0) {
  CheckDSafe(d_safe);
  // One tree per rigid group: a box, or all parts of one link of a mesh gripper (they move
  // together), so that preparing a width joins few trees.
  reference_pieces_ = gripper_.Pieces(gripper_.min_opening());
  std::vector<std::vector<Eigen::Vector3d>> group_samples;
  for (size_t i = 0; i < reference_pieces_.size(); ++i) {
    const int group = gripper_.RigidGroup(i);
    if (group >= static_cast<int>(group_samples.size())) {
      group_samples.resize(group + 1);
      group_pieces_.resize(group + 1, -1);
    }
    if (group_pieces_[group] < 0) group_pieces_[group] = static_cast<int>(i);
    const std::vector<Eigen::Vector3d> samples =
        gripper_.PieceSurfaceSamples(i, reference_pieces_[i]);
    group_samples[group].insert(group_samples[group].end(), samples.begin(), samples.end());
  }
  for (std::vector<Eigen::Vector3d>& samples : group_samples) {
    group_trees_.emplace_back(std::move(samples), kClearanceLeafSize);
  }
}

PreparedGripper ClearanceChecker::Prepare(double width) const {
  const std::vector<GripperPiece> pieces = gripper_.Pieces(width);
  std::vector<SampleTree::Part> parts;
  for (size_t g = 0; g < group_trees_.size(); ++g) {
    // Each group is rigid, so its tree moves with it (a box jaw's only slides).
    const int i = group_pieces_[g];
    parts.push_back({&group_trees_[g], pieces[i].X_GP * reference_pieces_[i].X_GP.inverse()});
  }
  return {width, SampleTree::Join(parts), GripperSdf(gripper_, pieces)};
}

double ClearanceChecker::NodeBound(const SampleTree::Node& node,
                                   const Eigen::Isometry3d& X_WG) const {
  return SampleValue(X_WG * node.centre) - node.radius - covering_radius_;
}

double ClearanceChecker::SampleBound(const Eigen::Vector3d& p_G,
                                     const Eigen::Isometry3d& X_WG) const {
  return SampleValue(X_WG * p_G) - covering_radius_;
}

bool ClearanceChecker::EnvironmentInside(const PreparedGripper& gripper,
                                         const Eigen::Isometry3d& X_WG) const {
  return DeepestEnvironmentPoint(gripper, X_WG) < std::numeric_limits<double>::infinity();
}

// A node's children with their bounds, the lower bound first: where a collision is likeliest.
struct ClearanceChecker::Children {
  int first, second;
  double first_bound, second_bound;
};

ClearanceChecker::Children ClearanceChecker::OrderedChildren(const SampleTree& tree,
                                                             const SampleTree::Node& node,
                                                             const Eigen::Isometry3d& X_WG,
                                                             long* count) const {
  Children c{node.left, node.right, NodeBound(tree.nodes()[node.left], X_WG),
             NodeBound(tree.nodes()[node.right], X_WG)};
  *count += 2;
  if (c.second_bound < c.first_bound) {
    std::swap(c.first, c.second), std::swap(c.first_bound, c.second_bound);
  }
  return c;
}

double ClearanceChecker::NodeClearance(const SampleTree& tree, int index, double bound,
                                       double cutoff, const Eigen::Isometry3d& X_WG,
                                       long* count) const {
  // A value at or above the cutoff cannot lower the minimum an ancestor takes, so any such
  // value serves: the node's own bound is one.
  if (bound >= cutoff) return bound;
  const SampleTree::Node& node = tree.nodes()[index];
  if (node.leaf()) {
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = node.begin; i < node.end; ++i) {
      lowest = std::min(lowest, SampleValue(X_WG * tree.samples()[i]));
    }
    *count += node.end - node.begin;
    return std::max(bound, lowest - covering_radius_);
  }
  const Children c = OrderedChildren(tree, node, X_WG, count);
  // Branch and bound, exact below the cutoff: a child's value is at least its bound, and once
  // the minimum so far is at most this node's bound, max(bound, min(children)) is the bound.
  const double lowest = NodeClearance(tree, c.first, c.first_bound, cutoff, X_WG, count);
  if (lowest <= bound) return bound;
  return std::max(bound, std::min(lowest, NodeClearance(tree, c.second, c.second_bound,
                                                        std::min(cutoff, lowest), X_WG, count)));
}

bool ClearanceChecker::NodeClear(const SampleTree& tree, int index, double bound,
                                 const Eigen::Isometry3d& X_WG, long* count, int* failed) const {
  if (bound >= d_safe_) return true;
  const SampleTree::Node& node = tree.nodes()[index];
  if (node.leaf()) {
    const double threshold = d_safe_ + covering_radius_;
    for (int i = node.begin; i < node.end; ++i) {
      ++*count;
      if (SampleValue(X_WG * tree.samples()[i]) < threshold) {
        *failed = i;
        return false;
      }
    }
    return true;
  }
  const Children c = OrderedChildren(tree, node, X_WG, count);
  return NodeClear(tree, c.first, c.first_bound, X_WG, count, failed) &&
         NodeClear(tree, c.second, c.second_bound, X_WG, count, failed);
}

double ClearanceChecker::SampleValue(const Eigen::Vector3d& p_W) const {
  if (mode_ == ClearanceMode::kConservative) {
    return grid_ ? grid_->LowerBound(p_W) : field_->LowerBound(p_W);
  }
  return grid_ ? grid_->Distance(p_W) : field_->Distance(p_W);
}

double ClearanceChecker::QuickUpperBound(const Eigen::Vector3d& p_W) const {
  return grid_ ? grid_->BandUpperBound(p_W) : field_->UpperBound(p_W);
}

double ClearanceChecker::DeepestEnvironmentPoint(const PreparedGripper& gripper,
                                                 const Eigen::Isometry3d& X_WG) const {
  double deepest = std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  for (const Eigen::Vector3d& e_W : environment_points_) {
    const double d = gripper.field.Distance(X_GW * e_W);
    if (d < 0) deepest = std::min(deepest, d);
  }
  return deepest;
}

double ClearanceChecker::Clearance(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG,
                                   long* queries) const {
  const double sphere_bound =
      SampleValue(X_WG * gripper_.BoundingSphereCentre()) - gripper_.BoundingSphereRadius();
  long count = 1;
  double tree_bound = std::numeric_limits<double>::infinity();
  if (!gripper.tree.nodes().empty()) {
    ++count;
    tree_bound = NodeClearance(gripper.tree, 0, NodeBound(gripper.tree.nodes()[0], X_WG),
                               std::numeric_limits<double>::infinity(), X_WG, &count);
  }
  if (queries) *queries += count;
  // Both are lower bounds of the clearance, so is the larger; IsClear uses the same two.
  return std::min(std::max(tree_bound, sphere_bound), DeepestEnvironmentPoint(gripper, X_WG));
}

bool ClearanceChecker::IsClear(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG,
                               long* queries, CollisionHint* hint) const {
  const std::vector<Eigen::Vector3d>& samples = gripper.tree.samples();
  if (hint && mode_ != ClearanceMode::kConservative) hint = nullptr;
  if (hint && hint->sample >= 0 && hint->sample < static_cast<int>(samples.size())) {
    if (queries) ++*queries;
    if (QuickUpperBound(X_WG * samples[hint->sample]) < d_safe_) return false;
  }
  const Eigen::Vector3d centre = X_WG * gripper_.BoundingSphereCentre();
  long count = 1;
  const bool sphere_clear = SampleValue(centre) - gripper_.BoundingSphereRadius() >= d_safe_;
  bool clear = true;
  if (!sphere_clear && !gripper.tree.nodes().empty()) {
    ++count;
    int failed = -1;
    clear =
        NodeClear(gripper.tree, 0, NodeBound(gripper.tree.nodes()[0], X_WG), X_WG, &count, &failed);
    if (hint && failed >= 0) hint->sample = failed;
  }
  if (!sphere_clear && clear) {
    clear = DeepestEnvironmentPoint(gripper, X_WG) == std::numeric_limits<double>::infinity();
  }
  if (queries) *queries += count;
  return clear;
}

}  // namespace placegrasp
