#pragma once

#include <Eigen/Geometry>
#include <map>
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

/// Reads a gripper from a URDF with urdfdom: every link's collision geometry (its visual
/// geometry where it has none) becomes a part, meshes through LoadMesh (package:// URIs resolved
/// by `packages`, other relative paths against the URDF's folder, `scale` applied), boxes,
/// cylinders and spheres as procedural meshes. Exactly one movable joint may lack a `mimic`: it
/// is the actuated one, and every other movable joint follows it through its mimic chain. A
/// part is on the palm when its link does not move with the actuated joint, otherwise on the
/// side of G its centre lies at the widest opening.
/// @throws std::invalid_argument with one sentence naming the file and the element at fault: an
/// unreadable or invalid URDF, a missing mesh or package, no or unknown TCP or finger link, a
/// mimic loop or an unknown mimicked joint, none or several actuated joints, joint limits that
/// cannot reach max_opening, an open part mesh, a gripper in millimetres.
MeshGripper ReadUrdfGripper(const UrdfGripperSpec& spec);

}  // namespace placegrasp
