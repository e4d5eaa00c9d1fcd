#include "core/placement/exact_clearance.h"

#include <gtest/gtest.h>

#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

TEST(ExactClearance, BoxDistancesAreExact) {
  // The palm is the widest box: it spans y ∈ [−0.06, 0.06]; the wall face at y = −0.13.
  const GripperModel gripper(GripperGeometry{}, 0.004);
  const auto wall = test::BoxPart("wall", {1, 0.02, 1}, test::Translation(0, -0.14, 0));
  EXPECT_NEAR(ExactClearance({wall}).Distance(gripper, 0.04, Eigen::Isometry3d::Identity()), 0.07,
              1e-9);
  const auto overlap = test::BoxPart("wall", {1, 0.02, 1}, test::Translation(0, -0.02, 0));
  EXPECT_EQ(ExactClearance({overlap}).Distance(gripper, 0.04, Eigen::Isometry3d::Identity()), 0.0);
}

TEST(ExactClearance, AGripperInsideAMeshSolidIsInContact) {
  const GripperModel gripper(GripperGeometry{}, 0.004);
  auto solid =
      test::AsMeshParts({test::BoxPart("block", {1, 1, 1}, Eigen::Isometry3d::Identity())});
  EXPECT_EQ(ExactClearance(solid).Distance(gripper, 0.04, Eigen::Isometry3d::Identity()), 0.0);
  auto far =
      test::AsMeshParts({test::BoxPart("block", {0.1, 0.1, 0.1}, test::Translation(0, 0, 0.5))});
  // Fingertips at z = 0.025, block face at z = 0.45.
  EXPECT_NEAR(ExactClearance(far).Distance(gripper, 0.04, Eigen::Isometry3d::Identity()), 0.425,
              1e-9);
}

}  // namespace
}  // namespace placegrasp
