#include "core/grasps/grasp_importers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "core/io/npy_array.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

const GripperGeometry kGripper;  // generic: finger length 0.05, opening 0.08

// graspnetAPI's gripper drawn from the hand-made row below: approach +x_g, closing +y_g,
// fingertips `depth` ahead of the translation.
TEST(ImportGraspNetNpy, ConvertsTheFrameAndKeepsTheFingertips) {
  test::TemporaryDirectory dir;
  // score, width, height, depth, R (identity), t, object id
  WriteNpy(dir.File("g.npy"), {1, 17},
           {0.7, 0.04, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.2, 0.3, 5});
  const std::vector<Grasp> grasps = ImportGraspNetNpy(dir.File("g.npy"), kGripper);
  ASSERT_EQ(grasps.size(), 1u);
  const Grasp& g = grasps[0];
  EXPECT_TRUE(g.X_WG.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));   // approach
  EXPECT_TRUE(g.X_WG.linear().col(1).isApprox(Eigen::Vector3d::UnitY()));   // closing
  EXPECT_TRUE(g.X_WG.linear().col(0).isApprox(-Eigen::Vector3d::UnitZ()));  // y × z
  EXPECT_TRUE(g.X_WG.translation().isApprox(Eigen::Vector3d(0.095, 0.2, 0.3)));
  // Our fingertips (z = +L/2) sit where graspnet's do (x = depth).
  EXPECT_TRUE((g.X_WG * Eigen::Vector3d(0, 0, 0.025)).isApprox(Eigen::Vector3d(0.12, 0.2, 0.3)));
  EXPECT_DOUBLE_EQ(g.width, 0.04);
  EXPECT_DOUBLE_EQ(g.quality, 0.7);
  EXPECT_EQ(g.source, "graspnet object 5");
}

// Round trip: our grasp → graspnet row (written from the convention, independently) → import.
TEST(ImportGraspNetNpy, RoundTripsRandomGrasps) {
  test::TemporaryDirectory dir;
  std::mt19937 rng(4);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> rows;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Isometry3d X_WG = test::RandomPose(
        rng, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)));
    poses.push_back(X_WG);
    const double depth = 0.01 + 0.001 * i;
    Eigen::Matrix3d R;  // x_g = z_G, y_g = y_G, z_g = x_g × y_g = −x_G
    R.col(0) = X_WG.linear().col(2);
    R.col(1) = X_WG.linear().col(1);
    R.col(2) = -X_WG.linear().col(0);
    const Eigen::Vector3d t = X_WG.translation() - (depth - 0.025) * R.col(0);
    rows.insert(rows.end(), {0.5, 0.03, 0.02, depth});
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) rows.push_back(R(r, c));
    }
    rows.insert(rows.end(), {t.x(), t.y(), t.z(), 1.0});
  }
  WriteNpy(dir.File("g.npy"), {20, 17}, rows);
  const std::vector<Grasp> grasps = ImportGraspNetNpy(dir.File("g.npy"), kGripper);
  ASSERT_EQ(grasps.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(grasps[i].X_WG.isApprox(poses[i], 1e-12)) << i;
}

TEST(ImportGraspNetNpy, RefusesBadRows) {
  test::TemporaryDirectory dir;
  const std::vector<double> good = {0.7, 0.04, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  auto with = [&](int k, double v) {
    std::vector<double> row = good;
    row[k] = v;
    return row;
  };
  const std::pair<std::vector<double>, std::string> cases[] = {
      {with(0, 1.3), "row 0: quality is 1.3, outside [0, 1]; rescale the scores"},
      {with(1, 0.2), "row 0: width is 0.2 m, outside the gripper's opening [0, 0.08]"},
      {with(4, 1.1), "row 0: its rotation"},
      {with(13, std::nan("")), "row 0: not finite"},
  };
  for (const auto& [row, message] : cases) {
    WriteNpy(dir.File("g.npy"), {1, 17}, row);
    try {
      ImportGraspNetNpy(dir.File("g.npy"), kGripper);
      ADD_FAILURE() << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  WriteNpy(dir.File("wrong.npy"), {2, 16}, std::vector<double>(32, 0.0));
  try {
    ImportGraspNetNpy(dir.File("wrong.npy"), kGripper);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("N x 17, this one is (2, 16)"), std::string::npos);
  }
}

TEST(ImportContactGraspNetJson, ConvertsTheFrankaHandFrame) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("c.json"))
      << R"({"poses": [[[1,0,0,0.1],[0,1,0,0.2],[0,0,1,0.3],[0,0,0,1]]],
             "widths": [0.05], "scores": [0.9]})";
  const std::vector<Grasp> grasps = ImportContactGraspNetJson(dir.File("c.json"), kGripper);
  ASSERT_EQ(grasps.size(), 1u);
  const Grasp& g = grasps[0];
  EXPECT_TRUE(g.X_WG.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(g.X_WG.linear().col(1).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(g.X_WG.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((g.X_WG * Eigen::Vector3d(0, 0, 0.025)).isApprox(Eigen::Vector3d(0.1, 0.2, 0.4053)));
  // Dispatch by contents.
  EXPECT_TRUE(
      ImportGrasps(dir.File("c.json"), Eigen::Isometry3d::Identity(), kGripper)[0].X_WG.isApprox(
          g.X_WG));
  std::ofstream(dir.File("short.json")) << R"({"poses": [], "widths": [0.05], "scores": []})";
  EXPECT_THROW(ImportContactGraspNetJson(dir.File("short.json"), kGripper), std::invalid_argument);
}

// Round trip through the array form: our grasp → Franka hand pose (from the convention, written
// independently) → N × 18 .npy → import, by name and by dispatch on the shape.
TEST(ImportContactGraspNetNpy, RoundTripsRandomGraspsAndIsFoundByShape) {
  test::TemporaryDirectory dir;
  std::mt19937 rng(9);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> rows;
  for (int i = 0; i < 10; ++i) {
    const Eigen::Isometry3d X_WG = test::RandomPose(
        rng, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)));
    poses.push_back(X_WG);
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // x_c = y_G, y_c = −x_G, z_c = z_G
    X_WC.linear() << X_WG.linear().col(1), -X_WG.linear().col(0), X_WG.linear().col(2);
    X_WC.translation() =
        X_WG.translation() - (kFrankaFingertipDepth - 0.025) * X_WG.linear().col(2);
    for (int k = 0; k < 16; ++k) rows.push_back(X_WC.matrix()(k / 4, k % 4));
    rows.insert(rows.end(), {0.02 + 0.001 * i, 0.1 * i});
  }
  WriteNpy(dir.File("c.npy"), {10, 18}, rows);
  const std::vector<Grasp> grasps = ImportContactGraspNetNpy(dir.File("c.npy"), kGripper);
  const std::vector<Grasp> dispatched =
      ImportGrasps(dir.File("c.npy"), Eigen::Isometry3d::Identity(), kGripper);
  ASSERT_EQ(grasps.size(), 10u);
  ASSERT_EQ(dispatched.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(grasps[i].X_WG.isApprox(poses[i], 1e-12)) << i;
    EXPECT_TRUE(dispatched[i].X_WG.isApprox(poses[i], 1e-12)) << i;
    EXPECT_DOUBLE_EQ(grasps[i].quality, 0.1 * i);
  }
  WriteNpy(dir.File("wrong.npy"), {3, 4, 4}, std::vector<double>(48, 0.0));
  try {
    ImportGrasps(dir.File("wrong.npy"), Eigen::Isometry3d::Identity(), kGripper);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is N x 17 (graspnetAPI) or N x 18 (Contact-GraspNet), "
                                         "this one is (3, 4, 4)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ImportGraspCsv, ReadsRowsWithAHeaderAndRefusesBadOnes) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("g.csv")) << "m00,m01,m02,m03,m10,m11,m12,m13,m20,m21,m22,m23,m30,m31,"
                                      "m32,m33,width,quality\n"
                                      "1,0,0,0.1,0,1,0,0.2,0,0,1,0.3,0,0,0,1,0.03,0.6\n";
  const std::vector<Grasp> grasps = ImportGraspCsv(dir.File("g.csv"), kGripper);
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_TRUE(grasps[0].X_WG.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_DOUBLE_EQ(grasps[0].width, 0.03);
  const std::pair<std::string, std::string> cases[] = {
      {"1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,0.03\n", "line 1: expected 18 numbers"},
      {"1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,0.03,0.5\n2,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,0.03,0.5\n",
       "line 2: its pose"},
      {"1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,2,0.03,0.5\n", "line 1: not a rigid transform"},
      {"1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,0.03,nan\n", "line 1: quality is nan, outside [0, 1]"},
      // A bad first row starts with a number: an error, not a header skipped.
      {"1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,0.03,0.5abc\n", "line 1: expected 18 numbers"},
      {"1;0;0;0;0;1;0;0;0;0;1;0;0;0;0;1;0.03;0.5\n", "line 1: expected 18 numbers"},
  };
  for (const auto& [text, message] : cases) {
    std::ofstream(dir.File("bad.csv")) << text;
    try {
      ImportGraspCsv(dir.File("bad.csv"), kGripper);
      ADD_FAILURE() << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ImportGrasps(dir.File("g.txt"), Eigen::Isometry3d::Identity(), kGripper),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
