#include "core/grasps/gripper_kinematics.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace placegrasp {
namespace {

// Samples of q over the actuated range for the monotonicity and pad checks.
constexpr int kRangeSamples = 200;

std::string Format(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

Eigen::Isometry3d JointMotion(const GripperJoint& joint, double q) {
  const double value = joint.multiplier * q + joint.offset;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == GripperJoint::Type::kPrismatic) motion.translation() = value * joint.axis;
  if (joint.type == GripperJoint::Type::kRevolute) {
    motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  }
  return motion;
}

}  // namespace

GripperKinematics::GripperKinematics(std::vector<Link> links, std::vector<GripperJoint> joints,
                                     double q_lower, double q_upper, FingerPad left,
                                     FingerPad right, int tcp_link, const Eigen::Isometry3d& X_LT)
    : links_(std::move(links)),
      joints_(std::move(joints)),
      q_lower_(q_lower),
      q_upper_(q_upper),
      left_(left),
      right_(right),
      tcp_link_(tcp_link),
      X_LT_(X_LT) {
  const int n = static_cast<int>(links_.size());
  if (n == 0) throw std::invalid_argument("the gripper has no links");
  const int m = static_cast<int>(joints_.size());
  auto valid_link = [n](int i) { return i >= 0 && i < n; };
  for (int j = 0; j < m; ++j) {
    const GripperJoint& joint = joints_[j];
    if (!valid_link(joint.parent_link) || !valid_link(joint.child_link) ||
        links_[joint.child_link].parent_joint != j) {
      throw std::invalid_argument("joint '" + joint.name + "' does not join two links of one tree");
    }
    if (joint.type != GripperJoint::Type::kFixed && std::abs(joint.axis.norm() - 1) > 1e-6) {
      throw std::invalid_argument("joint '" + joint.name + "' has an axis of length " +
                                  std::to_string(joint.axis.norm()) + "; give a unit axis");
    }
  }
  // Parents before children, from the root; a link never reached is not in the tree (or its
  // joints form a loop).
  std::vector<bool> reached(n, false);
  reached[0] = links_[0].parent_joint < 0;
  for (bool progress = true; progress;) {
    progress = false;
    for (int j = 0; j < m; ++j) {
      if (reached[joints_[j].parent_link] && !reached[joints_[j].child_link]) {
        reached[joints_[j].child_link] = progress = true;
        order_.push_back(j);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!reached[i] || (i > 0 && (links_[i].parent_joint < 0 || links_[i].parent_joint >= m))) {
      throw std::invalid_argument("link '" + links_[i].name + "' is not joined to the root link '" +
                                  links_[0].name + "'");
    }
  }
  if (!valid_link(left_.link) || !valid_link(right_.link) || !valid_link(tcp_link_)) {
    throw std::invalid_argument("a finger pad or the TCP names no link of the gripper");
  }
  if (!std::isfinite(q_lower_) || !std::isfinite(q_upper_) || !(q_lower_ < q_upper_)) {
    std::ostringstream m;
    m << "the actuated joint's range [" << q_lower_ << ", " << q_upper_
      << "] is empty, reversed or not finite; give lower < upper limits";
    throw std::invalid_argument(m.str());
  }

  // The pad distance must be strictly monotonic in q, and the pads on G's y axis throughout.
  double previous = PadDistance(q_lower_);
  const double first = previous;
  const double second = PadDistance(q_lower_ + (q_upper_ - q_lower_) / kRangeSamples);
  opens_with_q_ = second > first;
  for (int i = 0; i <= kRangeSamples; ++i) {
    const double q = q_lower_ + (q_upper_ - q_lower_) * i / kRangeSamples;
    const std::vector<Eigen::Isometry3d> X_RL = LinkPoses(q);
    const double d = PadDistance(X_RL);
    if (i > 0 && !(opens_with_q_ ? d > previous : d < previous)) {
      std::ostringstream m;
      m << "the pad distance is not strictly monotonic in the actuated joint: it is " << previous
        << " m and then " << d << " m near q = " << q
        << "; check the finger pads, the mimic multipliers and the joint limits";
      throw std::invalid_argument(m.str());
    }
    previous = d;
    const Eigen::Isometry3d X_GR = RootToGripper(X_RL).inverse();
    const Eigen::Vector3d p_left = X_GR * (X_RL[left_.link] * left_.p_LP);
    const Eigen::Isometry3d X_RT = X_RL[tcp_link_] * X_LT_;
    const Eigen::Vector3d tcp_in_G = X_GR * X_RT.translation();
    if (std::hypot(p_left.x(), p_left.z()) > kPadAxisTolerance || p_left.y() < -1e-9 ||
        std::hypot(tcp_in_G.x(), tcp_in_G.y()) > kPadAxisTolerance) {
      std::ostringstream m;
      m << "the TCP is not between the finger pads at q = " << q << ": in the TCP's axes the left "
        << "pad lies at " << Format(p_left) << " m from the pads' midpoint and the TCP at "
        << Format(tcp_in_G) << " m; the pads must lie on the TCP's y axis (left on +y), within "
        << kPadAxisTolerance << " m";
      throw std::invalid_argument(m.str());
    }
  }
  min_opening_ = std::min(first, previous);
  max_opening_ = std::max(first, previous);
}

std::vector<Eigen::Isometry3d> GripperKinematics::LinkPoses(double q) const {
  std::vector<Eigen::Isometry3d> X_RL(links_.size(), Eigen::Isometry3d::Identity());
  for (int j : order_) {
    const GripperJoint& joint = joints_[j];
    X_RL[joint.child_link] = X_RL[joint.parent_link] * joint.X_PJ * JointMotion(joint, q);
  }
  return X_RL;
}

double GripperKinematics::PadDistance(double q) const { return PadDistance(LinkPoses(q)); }

double GripperKinematics::PadDistance(const std::vector<Eigen::Isometry3d>& X_RL) const {
  return (X_RL[left_.link] * left_.p_LP - X_RL[right_.link] * right_.p_LP).norm();
}

double GripperKinematics::ActuatedValue(double width) const {
  if (!(width >= min_opening_ - 1e-9 && width <= max_opening_ + 1e-9)) {
    std::ostringstream m;
    m << "grasp width " << width << " m is outside the gripper's opening range [" << min_opening_
      << ", " << max_opening_ << "] m";
    throw std::invalid_argument(m.str());
  }
  double closed = opens_with_q_ ? q_lower_ : q_upper_, open = opens_with_q_ ? q_upper_ : q_lower_;
  // 60 halvings take any finite range below 1e-15 of itself.
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (closed + open);
    (PadDistance(mid) < width ? closed : open) = mid;
  }
  return 0.5 * (closed + open);
}

Eigen::Isometry3d GripperKinematics::RootToGripper(
    const std::vector<Eigen::Isometry3d>& X_RL) const {
  Eigen::Isometry3d X_RG = Eigen::Isometry3d::Identity();
  X_RG.linear() = (X_RL[tcp_link_] * X_LT_).linear();
  X_RG.translation() = 0.5 * (X_RL[left_.link] * left_.p_LP + X_RL[right_.link] * right_.p_LP);
  return X_RG;
}

std::vector<Eigen::Isometry3d> GripperKinematics::LinkPosesInGripperFrame(double width) const {
  std::vector<Eigen::Isometry3d> X_RL = LinkPoses(ActuatedValue(width));
  const Eigen::Isometry3d X_GR = RootToGripper(X_RL).inverse();
  for (Eigen::Isometry3d& X : X_RL) X = X_GR * X;
  return X_RL;
}

}  // namespace placegrasp
