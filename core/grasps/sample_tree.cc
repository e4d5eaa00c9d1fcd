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

SampleTree SampleTree::Moved(const Eigen::Isometry3d& motion) const {
  SampleTree moved = *this;
  for (Node& node : moved.nodes_) node.centre = motion * node.centre;
  for (Eigen::Vector3d& p : moved.samples_) p = motion * p;
  return moved;
}

SampleTree SampleTree::Join(const SampleTree& a, const SampleTree& b) {
  if (a.nodes_.empty()) return b;
  if (b.nodes_.empty()) return a;
  const Node &ra = a.nodes_[0], &rb = b.nodes_[0];
  Node root;
  // The smallest ball enclosing both roots' balls.
  const double d = (rb.centre - ra.centre).norm();
  if (d + rb.radius <= ra.radius) {
    root.centre = ra.centre, root.radius = ra.radius;
  } else if (d + ra.radius <= rb.radius) {
    root.centre = rb.centre, root.radius = rb.radius;
  } else {
    root.radius = 0.5 * (d + ra.radius + rb.radius);
    root.centre = ra.centre + (root.radius - ra.radius) / d * (rb.centre - ra.centre);
  }
  const int a_nodes = static_cast<int>(a.nodes_.size());
  const int a_samples = static_cast<int>(a.samples_.size());
  root.begin = 0, root.end = a_samples + static_cast<int>(b.samples_.size());
  root.left = 1, root.right = 1 + a_nodes;
  SampleTree joined;
  joined.nodes_.push_back(root);
  for (Node node : a.nodes_) {
    if (!node.leaf()) node.left += 1, node.right += 1;
    joined.nodes_.push_back(node);
  }
  for (Node node : b.nodes_) {
    if (!node.leaf()) node.left += 1 + a_nodes, node.right += 1 + a_nodes;
    node.begin += a_samples, node.end += a_samples;
    joined.nodes_.push_back(node);
  }
  joined.samples_ = a.samples_;
  joined.samples_.insert(joined.samples_.end(), b.samples_.begin(), b.samples_.end());
  return joined;
}

}  // namespace placegrasp
