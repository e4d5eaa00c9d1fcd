#include "core/sensing/point_cloud.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "core/io/npy_array.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

TEST(PointCloud, ReadsNpyAndPlyWithAndWithoutNormals) {
  test::TemporaryDirectory dir;
  WriteNpy(dir.File("p.npy"), {2, 3}, {0, 0, 0, 0.1, 0.2, 0.3});
  const PointCloud points = LoadPointCloud(dir.File("p.npy"));
  EXPECT_FALSE(points.has_normals());
  EXPECT_TRUE(points.points[1].isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  WriteNpy(dir.File("pn.npy"), {1, 6}, {1, 2, 3, 0, 0, 1});
  const PointCloud oriented = LoadPointCloud(dir.File("pn.npy"), 0.001);  // millimetres
  ASSERT_TRUE(oriented.has_normals());
  EXPECT_TRUE(oriented.points[0].isApprox(Eigen::Vector3d(0.001, 0.002, 0.003)));
  EXPECT_TRUE(oriented.normals[0].isApprox(Eigen::Vector3d::UnitZ()));
  // Our binary PLY, read back through assimp.
  WritePointCloudPly(oriented, dir.File("c.ply"));
  const PointCloud back = LoadPointCloud(dir.File("c.ply"));
  ASSERT_EQ(back.points.size(), 1u);
  ASSERT_TRUE(back.has_normals());
  EXPECT_TRUE(back.points[0].isApprox(oriented.points[0], 1e-6));
  std::ofstream(dir.File("ascii.ply")) << "ply\nformat ascii 1.0\nelement vertex 2\n"
                                          "property float x\nproperty float y\nproperty float z\n"
                                          "end_header\n0 0 0\n0.5 0 0\n";
  EXPECT_EQ(LoadPointCloud(dir.File("ascii.ply")).points.size(), 2u);
}

TEST(PointCloud, RefusesMalformedCloudsWithOneSentence) {
  test::TemporaryDirectory dir;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WriteNpy(dir.File("shape.npy"), {2, 4}, std::vector<double>(8, 0.0));
  WriteNpy(dir.File("nan.npy"), {2, 3}, {0, 0, 0, nan, 0, 0});
  WriteNpy(dir.File("normal.npy"), {1, 6}, {0, 0, 0, 0, 0, 2});
  WriteNpy(dir.File("mm.npy"), {2, 3}, {0, 0, 0, 500, 300, 100});
  WriteNpy(dir.File("empty.npy"), {0, 3}, {});
  std::ofstream(dir.File("cloud.xyz")) << "0 0 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"shape.npy", "must be an N x 3 (points) or N x 6 (points, normals) array, got shape (2, 4)"},
      {"nan.npy", "has a non-finite point (index 1); remove NaN and infinite points"},
      {"normal.npy", "has a normal of length 2 (index 0); normals must be unit vectors"},
      {"mm.npy", "spans 500 m, more than 20 m; if it is in millimetres, give scale: 0.001"},
      {"empty.npy", "holds no points"},
      {"cloud.xyz", "is neither .ply nor .npy"},
      {"absent.ply", "does not exist or is not a file"},
  };
  for (const auto& [file, sentence] : cases) {
    try {
      LoadPointCloud(dir.File(file));
      ADD_FAILURE() << file;
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(sentence), std::string::npos) << message;
      EXPECT_NE(message.find(dir.File(file)), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace placegrasp
