#include "core/grasps/urdf_gripper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/geometry/mesh_io.h"
#include "core/geometry/procedural_meshes.h"
#include "test_utilities/gripper_urdfs.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

using test::TemporaryDirectory;

UrdfGripperSpec SpecFor(const TemporaryDirectory& dir, const std::string& urdf) {
  UrdfGripperSpec spec;
  spec.urdf = dir.File("gripper.urdf");
  std::ofstream(spec.urdf) << urdf;
  spec.tcp_link = "palm";
  spec.X_LT.translation() = Eigen::Vector3d(0, 0, 0.02);
  spec.left_finger = "left", spec.right_finger = "right";
  spec.left_pad = spec.right_pad = Eigen::Vector3d(0, 0, 0.02);
  return spec;
}

// The sentence a malformed gripper gives: one line, naming the file.
std::string ErrorOf(const UrdfGripperSpec& spec) {
  try {
    ReadUrdfGripper(spec);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("gripper URDF " + spec.urdf + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(UrdfGripper, PrismaticJawsOpenToTheWidthAndKeepTheirSides) {
  TemporaryDirectory dir;
  const MeshGripper gripper = ReadUrdfGripper(SpecFor(dir, test::PrismaticUrdf()));
  EXPECT_DOUBLE_EQ(gripper.min_opening(), 0.0);
  EXPECT_NEAR(gripper.max_opening(), 0.08, 1e-12);
  ASSERT_EQ(gripper.parts().size(), 3u);
  EXPECT_EQ(gripper.parts()[0].side, GripperSide::kPalm);
  EXPECT_EQ(gripper.parts()[1].side, GripperSide::kLeft);
  EXPECT_EQ(gripper.parts()[2].side, GripperSide::kRight);
  for (double w : {0.0, 0.013, 0.08}) {
    const std::vector<Eigen::Isometry3d> X_GP = gripper.PartPoses(w);
    // The left finger's inner face at y = +w/2, the right one's at −w/2; G's origin midway
    // between the pads, at the fingers' mid-length.
    const Eigen::AlignedBox3d left = gripper.parts()[1].mesh_L.Transformed(X_GP[1]).Bounds();
    const Eigen::AlignedBox3d right = gripper.parts()[2].mesh_L.Transformed(X_GP[2]).Bounds();
    EXPECT_NEAR(left.min().y(), 0.5 * w, 1e-12) << w;
    EXPECT_NEAR(right.max().y(), -0.5 * w, 1e-12) << w;
    EXPECT_NEAR(left.center().z(), 0.0, 1e-12) << w;
    EXPECT_NEAR(gripper.kinematics().ActuatedValue(w), 0.5 * w, 1e-12) << w;
  }
  EXPECT_THROW(gripper.PartPoses(0.081), std::invalid_argument);
}

// Two knuckles on revolute joints about x at y = ±a, the right one mimicking the left with
// multiplier −1, each carrying its pad at distance L along its z. Turning the left knuckle by θ
// puts its pad at (0, a − L sin θ, L cos θ) and the right one's at (0, −a + L sin θ, L cos θ),
// so the opening is w = 2 (a − L sin θ), θ(w) = asin((a − w/2) / L), and G's origin (the pads'
// midpoint) is L cos θ above the palm.
TEST(UrdfGripper, LinkageKinematicsMatchAHandComputedCase) {
  const double a = test::kLinkageHinge, L = test::kLinkagePad;
  TemporaryDirectory dir;
  UrdfGripperSpec spec = SpecFor(dir, test::LinkageUrdf());
  spec.left_pad = spec.right_pad = Eigen::Vector3d(0, 0, L);
  const MeshGripper gripper = ReadUrdfGripper(spec);
  EXPECT_NEAR(gripper.min_opening(), 2 * (a - L * std::sin(0.5)), 1e-12);
  EXPECT_NEAR(gripper.max_opening(), 2 * (a - L * std::sin(-0.3)), 1e-12);
  for (double w : {0.05, 0.08, 0.12}) {
    const double theta = std::asin((a - 0.5 * w) / L);
    EXPECT_NEAR(gripper.kinematics().ActuatedValue(w), theta, 1e-9) << w;
    const std::vector<Eigen::Isometry3d> X_GL = gripper.kinematics().LinkPosesInGripperFrame(w);
    EXPECT_TRUE(X_GL[1].translation().isApprox(Eigen::Vector3d(0, a, -L * std::cos(theta)), 1e-9))
        << w << ": " << X_GL[1].translation().transpose();
    EXPECT_TRUE(X_GL[1].linear().isApprox(
        Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-9))
        << w;
    EXPECT_TRUE(X_GL[2].linear().isApprox(
        Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-9))
        << w;
    const Eigen::Vector3d pad = X_GL[1] * Eigen::Vector3d(0, 0, L);
    EXPECT_TRUE(pad.isApprox(Eigen::Vector3d(0, 0.5 * w, 0), 1e-9)) << pad.transpose();
  }
  EXPECT_EQ(gripper.parts()[1].side, GripperSide::kLeft);
  EXPECT_EQ(gripper.parts()[2].side, GripperSide::kRight);
}

TEST(UrdfGripper, MalformedGrippersGiveOneSentence) {
  TemporaryDirectory dir;
  UrdfGripperSpec spec = SpecFor(dir, test::PrismaticUrdf());
  spec.tcp_link = "flange";
  EXPECT_NE(ErrorOf(spec).find("tcp link 'flange' is not a link of this URDF"), std::string::npos);

  spec = SpecFor(dir, test::PrismaticUrdf(0.04, "", "<mesh filename=\"meshes/palm.stl\"/>"));
  EXPECT_NE(ErrorOf(spec).find("link 'palm' collision 0: mesh 'meshes/palm.stl' is not a file"),
            std::string::npos);

  spec =
      SpecFor(dir, test::PrismaticUrdf(0.04, "", "<mesh filename=\"package://hands/palm.stl\"/>"));
  EXPECT_NE(ErrorOf(spec).find("in package 'hands', which the gripper's packages: do not give"),
            std::string::npos);

  // j3 and j4 mimic each other; j1 drives the jaws.
  const std::string loop =
      "<link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"j3\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"a\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"j4\"/></joint>"
      "<joint name=\"j4\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"b\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"j3\"/></joint>";
  spec = SpecFor(dir, test::PrismaticUrdf(0.04, loop));
  EXPECT_NE(ErrorOf(spec).find("' mimic each other in a loop"), std::string::npos);

  spec = SpecFor(dir, test::PrismaticUrdf(0.02));
  spec.max_opening = 0.08;
  EXPECT_NE(ErrorOf(spec).find("the limits [0, 0.02] of joint 'j1' open the pads at most 0.04 m "
                               "apart, less than max_opening 0.08 m"),
            std::string::npos);

  spec = SpecFor(dir, test::PrismaticUrdf(-0.01));
  EXPECT_NE(ErrorOf(spec).find("range [0, -0.01] is empty, reversed or not finite"),
            std::string::npos);

  spec = SpecFor(dir, "<robot name=\"x\"><link name=\"palm\"></robot>");
  EXPECT_NE(ErrorOf(spec).find("is not a valid URDF ("), std::string::npos);

  // A palm of 30 × 120 × 40 "metres": the whole gripper in millimetres.
  spec = SpecFor(dir, test::PrismaticUrdf(0.04, "", "<box size=\"30 120 40\"/>"));
  EXPECT_NE(ErrorOf(spec).find("probably not in metres"), std::string::npos);

  spec = SpecFor(dir, test::PrismaticUrdf());
  spec.left_finger = "right", spec.right_finger = "left";
  EXPECT_NE(ErrorOf(spec).find("the TCP is not between the finger pads"), std::string::npos);
}

TEST(UrdfGripper, ThePandaHandOverTheSharedMeshes) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const UrdfGripperSpec spec = test::PandaUrdfSpec(data);
  const MeshGripper gripper = ReadUrdfGripper(spec);
  EXPECT_NEAR(gripper.max_opening(), 0.08, 1e-12);
  ASSERT_EQ(gripper.parts().size(), 9u);  // the hand mesh and four boxes per finger
  int left = 0, right = 0;
  for (const GripperPart& part : gripper.parts()) {
    left += part.side == GripperSide::kLeft, right += part.side == GripperSide::kRight;
  }
  EXPECT_EQ(left, 4);
  EXPECT_EQ(right, 4);
  for (double w : {0.0, 0.02, 0.08}) {
    const std::vector<Eigen::Isometry3d> X_GL = gripper.kinematics().LinkPosesInGripperFrame(w);
    const Eigen::Vector3d left_pad = X_GL[1] * spec.left_pad, right_pad = X_GL[2] * spec.right_pad;
    EXPECT_NEAR((left_pad - right_pad).norm(), w, 1e-12) << w;
    EXPECT_LT((left_pad - Eigen::Vector3d(0, 0.5 * w, 0)).norm(), 1e-12) << w;
    // The rubber tips' inner faces, 0.02 mm inside the pads by the published box sizes.
    const std::vector<Eigen::Isometry3d> X_GP = gripper.PartPoses(w);
    const Eigen::AlignedBox3d tip = gripper.parts()[4].mesh_L.Transformed(X_GP[4]).Bounds();
    EXPECT_NEAR(tip.min().y(), 0.5 * w - 0.00002, 1e-9) << w;
    // The hand body stays 0.10365 m behind the pads (the tips' centre above the hand frame).
    EXPECT_NEAR(X_GP[0].translation().z(), -(0.0584 + 0.04525), 1e-12) << w;
  }
}

TEST(MeshListGripper, JawsMoveByHalfTheOpening) {
  TemporaryDirectory dir;
  WritePly(BoxMesh({0.03, 0.1, 0.04}), dir.File("palm.ply"));
  WritePly(BoxMesh({0.01, 0.008, 0.04}), dir.File("finger.ply"));
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity(), left = palm, right = palm;
  palm.translation() = Eigen::Vector3d(0, 0, -0.04);
  left.translation() = Eigen::Vector3d(0, 0.004, 0);
  right.translation() = Eigen::Vector3d(0, -0.004, 0);
  const MeshGripper gripper =
      MeshListGripper({{dir.File("palm.ply"), palm, 1, GripperSide::kPalm},
                       {dir.File("finger.ply"), left, 1, GripperSide::kLeft},
                       {dir.File("finger.ply"), right, 1, GripperSide::kRight}},
                      0.06);
  const std::vector<Eigen::Isometry3d> X_GP = gripper.PartPoses(0.05);
  // The PLY files hold single-precision vertices.
  EXPECT_NEAR(gripper.parts()[1].mesh_L.Transformed(X_GP[1]).Bounds().min().y(), 0.025, 1e-8);
  EXPECT_NEAR(gripper.parts()[2].mesh_L.Transformed(X_GP[2]).Bounds().max().y(), -0.025, 1e-8);
  EXPECT_TRUE(X_GP[0].isApprox(Eigen::Isometry3d::Identity()));

  TriangleMesh open = BoxMesh({0.03, 0.1, 0.04});
  open.faces.pop_back();
  WritePly(open, dir.File("open.ply"));
  try {
    MeshListGripper({{dir.File("open.ply"), palm, 1, GripperSide::kPalm}}, 0.06);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gripper mesh " + dir.File("open.ply") +
                                         " is not a closed surface (3 boundary"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace placegrasp
