#pragma once

#include <sstream>
#include <string>

#include "core/grasps/urdf_gripper.h"

namespace placegrasp::test {

// A box-only prismatic gripper: a palm and two 10 × 8 × 40 mm fingers whose inner faces meet at
// y = 0 when closed, each on a joint of range [0, upper]; `extra` is inserted into <robot>.
inline std::string PrismaticUrdf(
    double upper = 0.04, const std::string& extra = "",
    const std::string& palm_geometry = "<box size=\"0.03 0.12 0.04\"/>") {
  std::ostringstream u;
  u << "<robot name=\"jaws\">\n"
    << "<link name=\"palm\"><collision><origin xyz=\"0 0 -0.02\"/><geometry>" << palm_geometry
    << "</geometry></collision></link>\n"
    << "<link name=\"left\"><collision><origin xyz=\"0 0.004 0.02\"/><geometry>"
       "<box size=\"0.01 0.008 0.04\"/></geometry></collision></link>\n"
    << "<link name=\"right\"><collision><origin xyz=\"0 -0.004 0.02\"/><geometry>"
       "<box size=\"0.01 0.008 0.04\"/></geometry></collision></link>\n"
    << "<joint name=\"j1\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"left\"/>"
       "<axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\""
    << upper << "\" effort=\"1\" velocity=\"1\"/></joint>\n"
    << "<joint name=\"j2\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"right\"/>"
       "<axis xyz=\"0 -1 0\"/><limit lower=\"0\" upper=\""
    << upper << "\" effort=\"1\" velocity=\"1\"/><mimic joint=\"j1\"/></joint>\n"
    << extra << "</robot>\n";
  return u.str();
}

// Two knuckles on revolute joints about x at y = ±kLinkageHinge, the right one mimicking the
// left with multiplier −1, each carrying its pad kLinkagePad along its z (a linkage).
inline constexpr double kLinkageHinge = 0.05, kLinkagePad = 0.06;
inline std::string LinkageUrdf() {
  const std::string knuckle =
      "<collision><origin xyz=\"0 0 0.03\"/><geometry>"
      "<box size=\"0.01 0.01 0.06\"/></geometry></collision>";
  std::ostringstream u;
  u << "<robot name=\"linkage\"><link name=\"palm\"><collision><origin xyz=\"0 0 -0.02\"/>"
    << "<geometry><box size=\"0.04 0.14 0.04\"/></geometry></collision></link>"
    << "<link name=\"left\">" << knuckle << "</link><link name=\"right\">" << knuckle << "</link>"
    << "<joint name=\"drive\" type=\"revolute\"><parent link=\"palm\"/><child link=\"left\"/>"
    << "<origin xyz=\"0 " << kLinkageHinge << " 0\"/><axis xyz=\"1 0 0\"/>"
    << "<limit lower=\"-0.3\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/></joint>"
    << "<joint name=\"follow\" type=\"revolute\"><parent link=\"palm\"/><child link=\"right\"/>"
    << "<origin xyz=\"0 " << -kLinkageHinge << " 0\"/><axis xyz=\"1 0 0\"/>"
    << "<limit lower=\"-0.5\" upper=\"0.3\" effort=\"1\" velocity=\"1\"/>"
    << "<mimic joint=\"drive\" multiplier=\"-1\" offset=\"0\"/></joint></robot>";
  return u.str();
}

// The Panda hand's URDF of experiments/grippers (as franka_hand.yaml gives it) over the shared
// franka_ros mesh in `data`.
inline UrdfGripperSpec PandaUrdfSpec(const std::string& data) {
  UrdfGripperSpec spec;
  spec.urdf = std::string(PLACEGRASP_SOURCE_DIR) + "/experiments/grippers/franka_hand.urdf";
  spec.packages["franka_ros"] = data + "/meshes/franka_ros";
  spec.tcp_link = "panda_hand";
  spec.X_LT.translation() = Eigen::Vector3d(0, 0, 0.1034);
  spec.left_finger = "panda_leftfinger", spec.right_finger = "panda_rightfinger";
  spec.left_pad = spec.right_pad = Eigen::Vector3d(0, 0, 0.04525);
  return spec;
}

}  // namespace placegrasp::test
