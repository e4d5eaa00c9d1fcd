#include <gtest/gtest.h>

#include <fstream>

#include "core/geometry/pose.h"
#include "core/grasps/grasp.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

class GraspFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    std::ofstream(dir_.File("grasps.json")) << text;
    return dir_.File("grasps.json");
  }
  test::TemporaryDirectory dir_;
};

TEST_F(GraspFile, RoundTripsAndMapsObjectFrame) {
  Grasp g;
  g.X_WG.linear() = RotationFromRpy({0.1, 0.2, 0.3});
  g.X_WG.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  g.width = 0.03, g.quality = 0.75, g.part = "rim", g.source = "test";
  const auto back = LoadGrasps(Write(GraspsToJson({g})), Eigen::Isometry3d::Identity(), 0.08);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].X_WG.isApprox(g.X_WG, 1e-15));
  EXPECT_EQ(back[0].part, "rim");
  EXPECT_DOUBLE_EQ(back[0].width, 0.03);

  Eigen::Isometry3d X_WO0 = Eigen::Isometry3d::Identity();
  X_WO0.translation() = Eigen::Vector3d(1, 0, 0);
  const auto object_frame = LoadGrasps(
      Write(R"({"frame": "object", "grasps": [{"pose": {"xyz": [0, 0, 0.1]}, "width": 0.02,
                 "quality": 0.5}]})"),
      X_WO0, 0.08);
  EXPECT_TRUE(object_frame[0].X_WG.translation().isApprox(Eigen::Vector3d(1, 0, 0.1)));
}

TEST_F(GraspFile, MalformedFilesNameTheGraspAndKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"not json", "grasps.json:1: (top level): expected a mapping of keys"},
      {R"({"grasps": [{"pose": {"xyz": [0,0,0]}, "width": 0.02}]})",
       "grasps.json:1: grasps[0].quality: missing; this key is required"},
      {R"({"grasps": [{"pose": {"xyz": [0,0,0]}, "width": 0.2, "quality": 0.5}]})",
       "grasps[0].width: is 0.2 m, outside the gripper's opening [0, 0.08]"},
      {R"({"grasps": [{"pose": {"xyz": [0,0,0]}, "width": 0.02, "quality": 1.5}]})",
       "grasps.json:1: grasps[0].quality: is 1.5, outside [0, 1]; rescale the scores before "
       "importing"},
      {R"({"grasps": [{"pose": {"matrix": [[1,0,0,0],[0,2,0,0],[0,0,1,0],[0,0,0,1]]},
           "width": 0.02, "quality": 0.5}]})",
       "grasps.json:1: grasps[0].pose: has a rotation that is not orthonormal"},
      {R"({"grasps": [{"pose": {"xyz": [0,0]}, "width": 0.02, "quality": 0.5}]})",
       "grasps.json:1: grasps[0].pose.xyz: expected 3 numbers, got 2"},
      {R"({"grasps": [{"pose": {"xyz": [0,0,0]}, "width": 0.02, "quality": 0.5, "score": 1}]})",
       "grasps.json:1: grasps[0].score: unknown key"},
      {R"({"frame": "camera", "grasps": []})",
       "grasps.json:1: frame: is 'camera'; expected \"world\" or \"object\""},
      {R"({"grasps": [{"pose": {"xyz": [0,0,0]}, "width": 0.02, "quality": 0.5,
           "quality": 0.7}]})",
       "grasps.json:2: grasps[0].quality: is given twice; keep one"},
      {R"({"grasps": [{"pose": {"xyz": [0,0,0]}, "width": [0.02], "quality": 0.5}]})",
       "grasps.json:1: grasps[0].width: expected a number"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      LoadGrasps(Write(text), Eigen::Isometry3d::Identity(), 0.08);
      ADD_FAILURE() << "accepted " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("grasps.json"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace placegrasp
