#include "core/grasps/sample_tree.h"

#include <algorithm>
#include <stdexcept>

namespace placegrasp {

SampleTree::SampleTree(std::vector<Eigen::Vector3d> samples, int leaf_size)
    : samples_(std::move(samples)) {
  if (leaf_size < 1) throw std::invalid_argument("a sample tree's leaves need at least 1 sample");
  if (!samples_.empty()) Build(0, static_cast<int>(samples_.size()), leaf_size);
}

int SampleTree::Build(int begin, int end, int leaf_size) {
  Eigen::AlignedBox3d box;
  for (int i = begin; i < end; ++i) box.extend(samples_[i]);
  Node node;
  node.centre = box.center();
  for (int i = begin; i < end; ++i) {
    node.radius = std::max(node.radius, (samples_[i] - node.centre).norm());
  }
  node.begin = begin, node.end = end;
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= leaf_size) return index;
  int axis;
  box.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(
      samples_.begin() + begin, samples_.begin() + middle, samples_.begin() + end,
      [axis](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a[axis] < b[axis]; });
  const int left = Build(begin, middle, leaf_size);
  const int right = Build(middle, end, leaf_size);
  nodes_[index].left = left, nodes_[index].right = right;
  return index;
}

namespace {

// The smallest ball enclosing the balls (a, ra) and (b, rb).
void EnclosingBall(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb,
                   Eigen::Vector3d* centre, double* radius) {
  const double d = (b - a).norm();
  if (d + rb <= ra) {
    *centre = a, *radius = ra;
  } else if (d + ra <= rb) {
    *centre = b, *radius = rb;
  } else {
    *radius = 0.5 * (d + ra + rb);
    *centre = a + (*radius - ra) / d * (b - a);
  }
}

}  // namespace

SampleTree SampleTree::Join(const std::vector<Part>& parts) {
  std::vector<const Part*> kept;
  size_t node_count = 0, sample_count = 0;
  for (const Part& part : parts) {
    if (part.tree->nodes_.empty()) continue;
    kept.push_back(&part);
    node_count += part.tree->nodes_.size();
    sample_count += part.tree->samples_.size();
  }
  SampleTree joined;
  if (kept.empty()) return joined;
  // Joining from the left puts the joins first, outermost first: [J_k−1, …, J_1, part 0, …].
  const int joins = static_cast<int>(kept.size()) - 1;
  joined.nodes_.resize(joins);
  joined.nodes_.reserve(joins + node_count);
  joined.samples_.reserve(sample_count);
  std::vector<int> roots;
  for (const Part* part : kept) {
    const int node_offset = static_cast<int>(joined.nodes_.size());
    const int sample_offset = static_cast<int>(joined.samples_.size());
    roots.push_back(node_offset);
    // A box jaw only slides, the palm stays: a shift is then all the motion does.
    const bool shift_only = part->motion.linear() == Eigen::Matrix3d::Identity();
    const Eigen::Vector3d shift = part->motion.translation();
    const auto move = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
      return shift_only ? Eigen::Vector3d(p + shift) : Eigen::Vector3d(part->motion * p);
    };
    for (Node node : part->tree->nodes_) {
      node.centre = move(node.centre);
      node.begin += sample_offset, node.end += sample_offset;
      if (!node.leaf()) node.left += node_offset, node.right += node_offset;
      joined.nodes_.push_back(node);
    }
    for (const Eigen::Vector3d& p : part->tree->samples_) joined.samples_.push_back(move(p));
  }
  // J_i (at index joins − i) joins J_i−1 (or part 0) with part i.
  for (int i = 1; i <= joins; ++i) {
    Node& join = joined.nodes_[joins - i];
    const int left = i == 1 ? roots[0] : joins - i + 1;
    const Node &l = joined.nodes_[left], &r = joined.nodes_[roots[i]];
    EnclosingBall(l.centre, l.radius, r.centre, r.radius, &join.centre, &join.radius);
    join.begin = l.begin, join.end = r.end;
    join.left = left, join.right = roots[i];
  }
  return joined;
}

}  // namespace placegrasp
