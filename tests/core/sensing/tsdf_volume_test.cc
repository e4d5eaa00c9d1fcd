#include "core/sensing/tsdf_volume.h"

#include <gtest/gtest.h>

namespace placegrasp {
namespace {

// A camera at z = 1 looking down −z_W at a flat depth of 0.8 m (the plane z = 0.2), with the
// image's left half missing (no depth).
DepthImage PlaneImage() {
  DepthImage image;
  image.intrinsics.width = 40, image.intrinsics.height = 40;
  image.intrinsics.fx = image.intrinsics.fy = 40, image.intrinsics.cx = image.intrinsics.cy = 19.5;
  image.X_WC = LookAt({0, 0, 1}, {0, 0, 0}, {0, 1, 0});
  image.depth.assign(1600, 0.8f);
  image.mask.assign(1600, 0);
  for (int v = 0; v < 40; ++v) {
    for (int u = 0; u < 20; ++u) image.depth[v * 40 + u] = 0;
  }
  return image;
}

TEST(TsdfVolume, FusesTheDistanceAlongTheRayAndNeverGuesses) {
  TsdfOptions options;
  options.region =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.1, 0.0), Eigen::Vector3d(0.1, 0.1, 0.4));
  options.voxel = 0.01;
  TsdfVolume volume(options);
  EXPECT_DOUBLE_EQ(volume.truncation(), 0.03);  // three voxels by default
  const DepthImage image = PlaneImage();
  volume.Integrate(image);
  volume.Integrate(image);  // a second identical view changes weights, not values
  const GridLattice& lattice = volume.lattice();
  const Eigen::Isometry3d X_CW = image.X_WC.inverse();
  int observed = 0;
  for (int k = 0; k < lattice.dims.z(); ++k) {
    for (int j = 0; j < lattice.dims.y(); ++j) {
      for (int i = 0; i < lattice.dims.x(); ++i) {
        const Eigen::Vector3d p = lattice.Node(i, j, k);
        const size_t n = lattice.Index(i, j, k);
        const Eigen::Vector3d p_C = X_CW * p;
        const double u = 40 * p_C.x() / p_C.z() + 19.5;
        const double along = (0.8 - p_C.z()) * p_C.norm() / p_C.z();
        if (std::lround(u) < 20 || along < -0.03) {
          EXPECT_EQ(volume.weight(n), 0) << p.transpose();
          continue;
        }
        ++observed;
        EXPECT_EQ(volume.weight(n), 2);
        EXPECT_NEAR(volume.tsdf(n), std::min(along, 0.03), 1e-6) << p.transpose();
      }
    }
  }
  EXPECT_GT(observed, 100);
  const auto conservative = volume.Occupancy(true), optimistic = volume.Occupancy(false);
  for (size_t n = 0; n < conservative.size(); ++n) {
    if (volume.weight(n) == 0) {
      EXPECT_EQ(conservative[n], 1);
      EXPECT_EQ(optimistic[n], 0);
    } else {
      EXPECT_EQ(conservative[n], volume.tsdf(n) < 0);
    }
  }
}

TEST(TsdfVolume, RefusesABadRegionOrAVolumeOverItsMemoryCap) {
  TsdfOptions options;
  EXPECT_THROW(TsdfVolume{options}, std::invalid_argument);  // empty region
  options.region = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(10));
  options.voxel = 0.001;
  try {
    TsdfVolume volume(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 2048 MB cap; use sensing.voxel"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace placegrasp
