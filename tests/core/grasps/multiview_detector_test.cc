#include "core/grasps/multiview_detector.h"

#include <gtest/gtest.h>

#include "core/geometry/procedural_meshes.h"
#include "core/sdf/mesh_sdf.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

// A block 3 cm wide in y and 12 cm long in x (too long for the 8 cm opening), 6 cm tall,
// standing on z = 0 at x0.
const Eigen::Vector3d kBlock(0.12, 0.03, 0.06);
const Eigen::Isometry3d kX_WO0 = test::Translation(0.4, 0.1, 0.03);

TEST(DetectorCameras, OneFromTheTopThenSidesSpreadOver180Degrees) {
  MultiviewOptions options;
  options.views = 3;
  const auto cameras = DetectorCameras(BoxMesh(kBlock).Transformed(kX_WO0), options);
  ASSERT_EQ(cameras.size(), 3u);
  EXPECT_TRUE(cameras[0].second.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(cameras[1].second.linear().col(2).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(cameras[2].second.linear().col(2).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  for (const auto& [intrinsics, X_WC] : cameras) EXPECT_EQ(intrinsics.width, options.resolution);
}

// From the top the block is a 3 × 12 cm rectangle: the only lines that fit the opening cross
// its 3 cm, so every planar grasp has that width (to a pixel) and none is wider than allowed.
TEST(MultiviewDetector, FindsTheBlocksWidthAndNothingWiderThanTheOpening) {
  const TriangleMesh block_W = BoxMesh(kBlock).Transformed(kX_WO0);
  MultiviewOptions options;
  const auto cameras = DetectorCameras(block_W, options);
  const MeshSdf sdf(block_W, "block");
  const DepthImage top = RenderDepth(sdf, cameras[0].first, cameras[0].second);
  const GripperGeometry gripper;
  const auto planar = DetectPlanarGrasps(top, gripper, options);
  ASSERT_GT(planar.size(), 20u);
  const double pixel =
      top.Depth(top.intrinsics.width / 2, top.intrinsics.height / 2) / top.intrinsics.fx;
  for (const PlanarGrasp& g : planar) {
    EXPECT_NEAR(g.width, 0.03 + 2 * options.finger_margin, 1.5 * pixel);
    EXPECT_LE(g.width, gripper.max_opening);
    EXPECT_GT(g.quality, 0);
    EXPECT_LE(g.quality, 1);
    EXPECT_LE(g.tcp_depth_min, g.tcp_depth_max);
  }
}

TEST(MultiviewDetector, LiftedGraspsHoldTheBlockAcrossItsWidth) {
  MultiviewOptions options;
  options.count = 60;
  const GripperGeometry gripper;
  const auto grasps = DetectMultiviewGrasps(BoxMesh(kBlock), kX_WO0, gripper, options);
  ASSERT_EQ(grasps.size(), 60u);
  const MeshSdf object_O(BoxMesh(kBlock), "block");
  const GripperModel model(gripper, 0.002);
  const SupportPlane support = SupportUnder(BoxMesh(kBlock), kX_WO0);
  int from_top = 0;
  for (const Grasp& g : grasps) {
    EXPECT_NEAR(std::abs(g.X_WG.linear().col(1).y()), 1.0, 0.02);  // closing across y
    EXPECT_LE(g.width, gripper.max_opening);
    EXPECT_TRUE(CheckAntipodal(object_O, model, kX_WO0.inverse() * g.X_WG, g.width, {}).ok);
    EXPECT_FALSE(ReachesBelowSupport(model, g.X_WG, g.width, support, options.approach_distance));
    from_top += g.source == "multiview view 1/3 (top)";
  }
  EXPECT_GT(from_top, 0);
  EXPECT_LT(from_top, 60);  // the side view along x sees the 3 cm as well
}

TEST(MultiviewDetector, SameSeedSameGraspsAndDifferentSeedDifferentDepths) {
  MultiviewOptions options;
  options.count = 20;
  options.seed = 4;
  const TriangleMesh mug = MugMesh(MugParameters{});
  const auto a = DetectMultiviewGrasps(mug, Eigen::Isometry3d::Identity(), {}, options);
  const auto b = DetectMultiviewGrasps(mug, Eigen::Isometry3d::Identity(), {}, options);
  ASSERT_EQ(a.size(), 20u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].X_WG.isApprox(b[i].X_WG, 0.0));
    EXPECT_EQ(a[i].source, b[i].source);
  }
  options.seed = 5;
  const auto c = DetectMultiviewGrasps(mug, Eigen::Isometry3d::Identity(), {}, options);
  bool any_different = false;
  for (size_t i = 0; i < std::min(a.size(), c.size()); ++i) {
    any_different |= !a[i].X_WG.isApprox(c[i].X_WG);
  }
  EXPECT_TRUE(any_different);
}

TEST(MultiviewDetector, ObjectsWiderThanTheOpeningGetNoGrasps) {
  EXPECT_TRUE(DetectMultiviewGrasps(BoxMesh({0.2, 0.2, 0.2}), test::Translation(0, 0, 0.1), {},
                                    MultiviewOptions{})
                  .empty());
}

TEST(MultiviewDetector, ValidatesOptions) {
  MultiviewOptions options;
  options.views = 0;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = MultiviewOptions{};
  options.depth_step = -1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  DepthImage wrong;
  wrong.intrinsics = {4, 4, 1, 1, 2, 2};
  EXPECT_THROW(DetectPlanarGrasps(wrong, {}, MultiviewOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
