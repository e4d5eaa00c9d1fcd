#include "core/grasps/grasp_quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

TEST(CentreOfMass, IsTheBoxCentreWhereverTheBoxIs) {
  const TriangleMesh box = BoxMesh({0.1, 0.04, 0.02})
                               .Transformed(Eigen::Translation3d(0.3, -0.2, 0.05) *
                                            Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  EXPECT_LT((box.CentreOfMass() - Eigen::Vector3d(0.3, -0.2, 0.05)).norm(), 1e-12);
}

// A mug's mass lies in its body: its centre of mass is on the body's axis, not at the box
// centre that the handle pulls sideways.
TEST(CentreOfMass, OfAMugLiesNearerItsAxisThanItsBoundsCentre) {
  const MugParameters mug;
  const TriangleMesh mesh = MugMesh(mug);
  const Eigen::Vector3d com = mesh.CentreOfMass();
  const Eigen::Vector3d centre = mesh.Bounds().center();
  EXPECT_LT(com.head<2>().norm(), centre.head<2>().norm());
  EXPECT_GT(com.z(), 0);
  EXPECT_LT(com.z(), mug.height);
}

// Hand-made grasps on a 10 × 4 × 2 cm box: through the centre beats off it, and a normal deep in
// the friction cone beats one at its edge.
TEST(AntipodalQuality, OrdersHandMadeGrasps) {
  const AntipodalQuality quality(BoxMesh({0.1, 0.04, 0.02}), 0.5);
  const Eigen::Vector3d across(0, 0.02, 0);
  const Eigen::Vector3d centre(0, 0, 0), off(0.04, 0, 0);
  const double aligned = 1.0, edge = std::cos(std::atan(0.5));
  EXPECT_DOUBLE_EQ(quality(aligned, centre - across, centre + across), 1.0);
  EXPECT_GT(quality(aligned, centre - across, centre + across),
            quality(aligned, off - across, off + across));
  EXPECT_GT(quality(aligned, off - across, off + across),
            quality(edge, off - across, off + across));
  EXPECT_DOUBLE_EQ(quality.Alignment(edge), 0.0);
  // Gravity's lever arm: 4 cm of the box's 5.48 cm largest radius.
  const double radius = std::sqrt(0.05 * 0.05 + 0.02 * 0.02 + 0.01 * 0.01);
  EXPECT_NEAR(quality.Centring(off - across, off + across), 1 - 0.04 / radius, 1e-12);
  // Along the axis the lever arm does not change.
  EXPECT_NEAR(quality.Centring(off, off + 2 * across), quality.Centring(off - across, off + across),
              1e-12);
}

}  // namespace
}  // namespace placegrasp
