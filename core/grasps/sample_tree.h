#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace placegrasp {

/// Samples per leaf of the clearance checks' trees (the gripper's and the placed object's):
/// smaller leaves cull more finely but cost more node lookups (bench/ measures the trade).
inline constexpr int kClearanceLeafSize = 8;

/// A bounding-ball hierarchy over a gripper's surface samples (frame G), for Lipschitz early
/// outs: a node holds the samples [begin, end) of samples() in a ball of `radius` about
/// `centre`. If the clearance field's lower bound at the centre exceeds the radius (plus the
/// samples' covering radius) by d_safe, no point the node covers can be closer than d_safe, and
/// none of its samples need be looked at. Built by median splits along the longest extent.
class SampleTree {
 public:
  struct Node {
    Eigen::Vector3d centre;
    double radius = 0;
    int begin = 0, end = 0;
    int left = -1, right = -1;  ///< children, or −1 for a leaf
    bool leaf() const { return left < 0; }
  };

  SampleTree() = default;
  /// @param leaf_size at most this many samples in a leaf (≥ 1).
  SampleTree(std::vector<Eigen::Vector3d> samples, int leaf_size);

  /// A tree moved rigidly (centres and samples; a rigid motion keeps the radii), as one part of
  /// a joined tree.
  struct Part {
    const SampleTree* tree;
    Eigen::Isometry3d motion;
  };
  /// One tree over the parts, each moved, in one pass: parts are joined from the left, each
  /// join a node whose ball encloses its two children's balls (the tree so far, then the next
  /// part; samples in the parts' order). Empty parts are left out.
  static SampleTree Join(const std::vector<Part>& parts);

  const std::vector<Node>& nodes() const { return nodes_; }  ///< nodes()[0] is the root
  /// The samples, reordered so that every node's are contiguous.
  const std::vector<Eigen::Vector3d>& samples() const { return samples_; }

 private:
  int Build(int begin, int end, int leaf_size);

  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3d> samples_;
};

}  // namespace placegrasp
