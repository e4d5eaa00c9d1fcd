#include "core/sensing/simulated_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

CameraIntrinsics Intrinsics() {
  CameraIntrinsics k;
  k.width = k.height = 100, k.fx = k.fy = 100, k.cx = k.cy = 49.5;
  return k;
}

// A wide plate 1 m below a camera looking straight down: every pixel sees it at 1 m.
TEST(SimulateDepth, NoiseHasTheModelsSpreadAndLevelZeroIsExact) {
  const MeshSdf plate(BoxMesh(Eigen::Vector3d(4, 4, 0.02)), "plate");
  const Eigen::Isometry3d X_WC = LookAt({0, 0, 1.01}, {0, 0, 0}, {0, 1, 0});
  DepthNoise noise;
  noise.level = 0;
  const DepthImage exact = SimulateDepth(plate, nullptr, Intrinsics(), X_WC, noise, 0);
  for (float d : exact.depth) EXPECT_NEAR(d, 1.0, 1e-6);
  noise.level = 2;
  const DepthImage noisy = SimulateDepth(plate, nullptr, Intrinsics(), X_WC, noise, 0);
  double sum = 0, squares = 0;
  int n = 0;
  for (float d : noisy.depth) {
    ASSERT_GT(d, 0);  // no grazing pixel on a plate seen head-on
    EXPECT_NEAR(std::round(d / DepthNoise::kQuantum) * DepthNoise::kQuantum, d, 1e-6);
    sum += d - 1.0, squares += (d - 1.0) * (d - 1.0), ++n;
  }
  const double sigma = noise.Sigma(1.0);  // 2 · (1.2 + 1.9 · 0.36) mm = 3.77 mm
  EXPECT_NEAR(sigma, 0.003768, 1e-6);
  EXPECT_NEAR(sum / n, 0.0, 0.0003);  // 10,000 draws: the mean is within 4 standard errors
  // Rounding to 1 mm adds 1/12 mm² of variance.
  EXPECT_NEAR(std::sqrt(squares / n), std::sqrt(sigma * sigma + 1e-6 / 12), 0.1 * sigma);
  const DepthImage again = SimulateDepth(plate, nullptr, Intrinsics(), X_WC, noise, 0);
  EXPECT_EQ(again.depth, noisy.depth);  // seeded
}

// A plate seen almost edge-on loses its pixels; a sphere on it is masked as the object.
TEST(SimulateDepth, DropsGrazingPixelsAndMasksTheObject) {
  TriangleMesh scene = BoxMesh(Eigen::Vector3d(4, 4, 0.02));
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation().z() = 0.06;
  const TriangleMesh ball = SphereMesh(0.05, 48).Transformed(up);
  scene.Append(ball);
  const MeshSdf everything(scene, "scene"), object(ball, "ball");
  DepthNoise noise;
  noise.level = 1;  // drops beyond 80°
  const Eigen::Isometry3d grazing = LookAt({0, -3, 0.3}, {0, 0, 0}, {0, 0, 1});
  const DepthImage far = SimulateDepth(everything, &object, Intrinsics(), grazing, noise, 1);
  int dropped_floor = 0, seen_ball = 0;
  for (int v = 0; v < 100; ++v) {
    for (int u = 0; u < 100; ++u) {
      const size_t i = v * 100 + u;
      if (far.mask[i]) {
        ++seen_ball;
        EXPECT_GT(far.depth[i], 0);
      }
      if (v > 60 && far.depth[i] == 0) ++dropped_floor;
    }
  }
  EXPECT_GT(seen_ball, 10);
  EXPECT_GT(dropped_floor, 100);
  EXPECT_THROW(SurroundingCameras(Eigen::AlignedBox3d(), 2), std::invalid_argument);
  const auto cameras = SurroundingCameras(
      Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1)), 2);
  ASSERT_EQ(cameras.size(), 2u);
  // Opposite sides of the box's centre (0, 0, 0.5), at the same height, both looking at it.
  const Eigen::Vector3d a = cameras[0].second.translation(), b = cameras[1].second.translation();
  EXPECT_NEAR(a.z(), b.z(), 1e-9);
  EXPECT_TRUE(a.head<2>().isApprox(-b.head<2>(), 1e-9));
  for (const auto& [K, X_WC] : cameras) {
    const Eigen::Vector3d to_centre =
        (Eigen::Vector3d(0, 0, 0.5) - X_WC.translation()).normalized();
    EXPECT_TRUE(X_WC.linear().col(2).isApprox(to_centre, 1e-9));
  }
}

}  // namespace
}  // namespace placegrasp
