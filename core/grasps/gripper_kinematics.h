#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace placegrasp {

/// One joint of a gripper's kinematic tree, driven by the gripper's single actuated value q:
/// its own value is multiplier · q + offset (a URDF `mimic`, resolved to the actuated joint; the
/// actuated joint itself has multiplier 1, offset 0; a fixed joint has multiplier 0).
struct GripperJoint {
  enum class Type { kFixed, kPrismatic, kRevolute };
  std::string name;
  Type type = Type::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< parent link → joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit, in the joint frame
  double multiplier = 0, offset = 0;
};

/// A finger pad: a point on the inner surface of a finger link, in that link's frame.
struct FingerPad {
  int link = -1;
  Eigen::Vector3d p_LP = Eigen::Vector3d::Zero();
};

/// The kinematics of a parallel gripper: a tree of links (link 0 is the root) whose joints all
/// follow one actuated value q ∈ [q_lower, q_upper], and the two finger pads, left first. The
/// opening width at q is the distance between the pads; it must be strictly monotonic in q, so
/// that every width in the opening range has one q (prismatic jaws: linear; linkages: solved).
///
/// Gripper frame G at width w (DESIGN §2): origin at the pads' midpoint, axes those of the TCP
/// frame, which is given on a link (X_LT); the pads must lie on G's y axis, the left one on +y,
/// within kPadAxisTolerance, at every width, or the TCP is not between the pads.
class GripperKinematics {
 public:
  static constexpr double kPadAxisTolerance = 0.002;  ///< [m]

  struct Link {
    std::string name;
    int parent_joint = -1;  ///< -1 for the root
  };

  /// @throws std::invalid_argument naming the joint or link at fault (no tree, a reversed or
  /// non-finite range, a pad width that is not monotonic in q, pads off the TCP's y axis).
  GripperKinematics(std::vector<Link> links, std::vector<GripperJoint> joints, double q_lower,
                    double q_upper, FingerPad left, FingerPad right, int tcp_link,
                    const Eigen::Isometry3d& X_LT);

  const std::vector<Link>& links() const { return links_; }
  double min_opening() const { return min_opening_; }
  double max_opening() const { return max_opening_; }

  /// Every link's pose in the root frame at actuated value q.
  std::vector<Eigen::Isometry3d> LinkPoses(double q) const;
  /// The distance between the pads at q.
  double PadDistance(double q) const;
  /// The q at which the pads are `width` apart (bisection on the monotonic pad distance).
  /// @throws std::invalid_argument unless min_opening ≤ width ≤ max_opening.
  double ActuatedValue(double width) const;
  /// Every link's pose in G at opening `width`.
  std::vector<Eigen::Isometry3d> LinkPosesInGripperFrame(double width) const;

 private:
  Eigen::Isometry3d RootToGripper(const std::vector<Eigen::Isometry3d>& X_RL) const;
  double PadDistance(const std::vector<Eigen::Isometry3d>& X_RL) const;

  std::vector<Link> links_;
  std::vector<GripperJoint> joints_;
  std::vector<int> order_;  ///< joints, parents before children
  double q_lower_, q_upper_;
  FingerPad left_, right_;
  int tcp_link_;
  Eigen::Isometry3d X_LT_;
  double min_opening_ = 0, max_opening_ = 0;
  bool opens_with_q_ = true;
};

}  // namespace placegrasp
