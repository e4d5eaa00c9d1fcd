#include "core/grasps/antipodal_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/geometry/procedural_meshes.h"
#include "core/sdf/mesh_sdf.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

TEST(AntipodalSampler, SameSeedSameGraspsAndDifferentSeedDifferent) {
  AntipodalOptions options;
  options.count = 30;
  options.seed = 5;
  const TriangleMesh mug = MugMesh(MugParameters{});
  const auto a =
      SampleAntipodalGrasps(mug, Eigen::Isometry3d::Identity(), GripperGeometry{}, options);
  const auto b =
      SampleAntipodalGrasps(mug, Eigen::Isometry3d::Identity(), GripperGeometry{}, options);
  ASSERT_EQ(a.size(), 30u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].X_WG.isApprox(b[i].X_WG, 0.0));
    EXPECT_EQ(a[i].width, b[i].width);
  }
  options.seed = 6;
  const auto c =
      SampleAntipodalGrasps(mug, Eigen::Isometry3d::Identity(), GripperGeometry{}, options);
  EXPECT_FALSE(c[0].X_WG.isApprox(a[0].X_WG));
}

// On a box 0.03 wide in y (and too wide for the gripper in x and z), every grasp closes across
// y: width 0.03 + 2·margin, contacts on the two y faces, within the opening, not penetrating.
TEST(AntipodalSampler, GraspsABoxAcrossItsGraspableWidth) {
  const Eigen::Vector3d size(0.12, 0.03, 0.1);
  const TriangleMesh box = BoxMesh(size);
  AntipodalOptions options;
  options.count = 40;
  Eigen::Isometry3d X_WO0 = test::Translation(0.5, 0.2, 0.05);
  const GripperGeometry gripper;
  const auto grasps = SampleAntipodalGrasps(box, X_WO0, gripper, options);
  ASSERT_EQ(grasps.size(), 40u);
  const MeshSdf sdf(box.Transformed(X_WO0), "box");
  const GripperModel model(gripper, 0.002);
  double lowest = 1, highest = 0;
  for (const Grasp& g : grasps) {
    EXPECT_NEAR(g.width, 0.03 + 2 * options.finger_margin, 1e-9);
    EXPECT_LE(g.width, gripper.max_opening);
    EXPECT_NEAR(std::abs(g.X_WG.linear().col(1).y()), 1.0, 1e-9);  // closing axis along y
    // Parallel faces: full alignment; the centring varies with the contacts' place.
    EXPECT_GE(g.quality, 0.5);
    EXPECT_LE(g.quality, 1.0);
    lowest = std::min(lowest, g.quality), highest = std::max(highest, g.quality);
    EXPECT_NEAR(g.X_WG.linear().col(2).dot(g.X_WG.linear().col(1)), 0.0, 1e-12);
    for (const auto& p : model.SurfaceSamples(g.width)) {
      ASSERT_GE(sdf.Distance(g.X_WG * p), -1e-4);
    }
    EXPECT_EQ(g.source, "antipodal");
  }
  EXPECT_GT(highest - lowest, 0.05);  // Eq. 1a has something to choose by
}

TEST(AntipodalSampler, ObjectsWiderThanTheOpeningGetNoGrasps) {
  AntipodalOptions options;
  options.count = 5;
  const auto grasps = SampleAntipodalGrasps(BoxMesh({0.2, 0.2, 0.2}), Eigen::Isometry3d::Identity(),
                                            GripperGeometry{}, options);
  EXPECT_TRUE(grasps.empty());
}

TEST(AntipodalSampler, ValidatesOptions) {
  AntipodalOptions options;
  options.friction = 0;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
