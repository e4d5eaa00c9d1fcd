#include "core/sdf/environment.h"

#include <gtest/gtest.h>

#include "core/geometry/procedural_meshes.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

TEST(Environment, FieldIsTheUnionOfItsParts) {
  const Environment environment({test::BoxPart("a", {0.1, 0.1, 0.1}, test::Translation(0, 0, 0)),
                                 test::BoxPart("b", {0.1, 0.1, 0.1}, test::Translation(1, 0, 0))});
  EXPECT_NEAR(environment.field()->Distance({0.5, 0, 0}), 0.45, 1e-15);
  EXPECT_NEAR(environment.field()->Distance({1.2, 0, 0}), 0.15, 1e-15);
  EXPECT_TRUE(environment.Bounds().contains(Eigen::Vector3d(1.04, 0, 0)));
}

// One representative point in every connected piece: a primitive's centre, one vertex per
// component of a mesh (the clearance check's guard against parts hidden inside the gripper).
TEST(Environment, HasARepresentativePointInEveryPiece) {
  EnvironmentPart mesh;
  mesh.name = "two_blocks";
  mesh.shape = EnvironmentPart::Shape::kMesh;
  mesh.mesh = BoxMesh({0.02, 0.02, 0.02});
  mesh.mesh.Append(BoxMesh({0.02, 0.02, 0.02}).Transformed(test::Translation(0.1, 0, 0)));
  mesh.X_WP = test::Translation(0, 0.5, 0);
  const Environment environment(
      {test::BoxPart("table", {1, 1, 0.04}, test::Translation(0, 0, -0.02)), mesh});
  const auto& points = environment.representative_points();
  ASSERT_EQ(points.size(), 3u);
  EXPECT_TRUE(points[0].isApprox(Eigen::Vector3d(0, 0, -0.02)));
  int near_first = 0, near_second = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    near_first += (points[i] - Eigen::Vector3d(0, 0.5, 0)).norm() < 0.02;
    near_second += (points[i] - Eigen::Vector3d(0.1, 0.5, 0)).norm() < 0.02;
  }
  EXPECT_EQ(near_first, 1);
  EXPECT_EQ(near_second, 1);
}

TEST(Environment, RejectsAnEmptyList) { EXPECT_THROW(Environment({}), std::invalid_argument); }

}  // namespace
}  // namespace placegrasp
