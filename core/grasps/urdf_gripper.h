#pragma once

#include <Eigen/Geometry>
#include <map>
#include <stdexcept>
#include <string>

#include "core/grasps/mesh_gripper.h"

namespace placegrasp {

/// What a scene says of a gripper given as a URDF (README "Grippers from URDF").
struct UrdfGripperSpec {
  std::string urdf;                             ///< path of the URDF file
  std::map<std::string, std::string> packages;  ///< package name → folder, for package:// URIs
  std::string tcp_link;                         ///< the link the TCP is given on
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();  ///< the TCP in that link's frame
  std::string left_finger, right_finger;                   ///< the links that carry the pads
  Eigen::Vector3d left_pad = Eigen::Vector3d::Zero(), right_pad = Eigen::Vector3d::Zero();
  double max_opening = 0;  ///< the widest opening used; 0: the widest the joints reach
};

/// What ReadUrdfGripper throws: one sentence naming the URDF, and the spec's own field at fault
/// when it is one ("tcp.link", "fingers[0].link", "fingers[1].link", "max_opening"), so that a
/// scene file's reader can point at that key; empty when the URDF itself is at fault.
class UrdfGripperError : public std::invalid_argument {
 public:
  UrdfGripperError(std::string field, const std::string& what)
      : std::invalid_argument(what), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Reads a gripper from a URDF with urdfdom: every link's collision geometry (its visual
/// geometry where it has none) becomes a part, meshes through LoadMesh (package:// URIs resolved
/// by `packages`, other relative paths against the URDF's folder, `scale` applied), boxes,
/// cylinders and spheres as procedural meshes. Exactly one movable joint may lack a `mimic`: it
/// is the actuated one, and every other movable joint follows it through its mimic chain. A
/// part is on the palm when its link does not move with the actuated joint, otherwise on the
/// side of G its centre lies at the widest opening.
/// @throws UrdfGripperError with one sentence naming the file and the element at fault: an
/// unreadable or invalid URDF, a missing mesh or package, no or unknown TCP or finger link, a
/// mimic loop or an unknown mimicked joint, none or several actuated joints, joint limits that
/// cannot reach max_opening, an open part mesh, a gripper in millimetres.
MeshGripper ReadUrdfGripper(const UrdfGripperSpec& spec);

}  // namespace placegrasp
