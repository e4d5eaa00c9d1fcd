#include "core/sdf/composite_sdf.h"

#include <gtest/gtest.h>

#include <memory>

#include "core/geometry/pose.h"
#include "core/sdf/primitive_sdf.h"
#include "test_utilities/gradient_checker.h"

namespace placegrasp {
namespace {

Eigen::Isometry3d Pose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = RotationFromRpy(rpy);
  pose.translation() = xyz;
  return pose;
}

TEST(PosedSdf, MovesTheFieldAndRotatesItsGradient) {
  const auto box = std::make_shared<BoxSdf>(Eigen::Vector3d(0.2, 0.4, 0.6));
  const Eigen::Isometry3d X_WS = Pose({1, 2, 3}, {0.3, 0.2, 0.9});
  const PosedSdf posed(box, X_WS);
  const Eigen::Vector3d p_S(0.25, 0.1, -0.2);
  EXPECT_NEAR(posed.Distance(X_WS * p_S), box->Distance(p_S), 1e-14);
  EXPECT_TRUE(test::GradientMatches(posed, X_WS * p_S));
  EXPECT_TRUE(posed.Bounds().contains(X_WS * Eigen::Vector3d(0.1, 0.2, 0.3)));
}

TEST(PosedSdf, RejectsNonRigidPose) {
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 2;
  EXPECT_THROW(PosedSdf(std::make_shared<SphereSdf>(1), scaled), std::invalid_argument);
}

TEST(UnionSdf, IsTheMinimumAndExactOutside) {
  const auto a = std::make_shared<PosedSdf>(std::make_shared<SphereSdf>(0.1),
                                            Pose({0, 0, 0}, Eigen::Vector3d::Zero()));
  const auto b = std::make_shared<PosedSdf>(std::make_shared<SphereSdf>(0.1),
                                            Pose({0.5, 0, 0}, Eigen::Vector3d::Zero()));
  const UnionSdf both({a, b});
  EXPECT_DOUBLE_EQ(both.Distance({0.25, 0, 0}), 0.15);
  EXPECT_DOUBLE_EQ(both.Distance({0.7, 0, 0}), 0.1);
  EXPECT_TRUE(test::GradientMatches(both, {0.6, 0.1, 0.05}));
  EXPECT_TRUE(both.Bounds().contains(Eigen::Vector3d(0.55, 0.05, 0)));
}

TEST(UnionSdf, LatticeSamplesAreTheNodewiseMinimum) {
  const auto a = std::make_shared<BoxSdf>(Eigen::Vector3d(0.1, 0.1, 0.1));
  const auto b = std::make_shared<PosedSdf>(std::make_shared<SphereSdf>(0.05),
                                            Pose({0.1, 0, 0}, Eigen::Vector3d::Zero()));
  const UnionSdf both({a, b});
  GridLattice lattice;
  lattice.origin = Eigen::Vector3d::Constant(-0.1);
  lattice.voxel = 0.02;
  lattice.dims = Eigen::Vector3i(16, 11, 11);
  std::vector<float> values;
  both.SampleLattice(lattice, 1.0, &values);  // band covers everything: exact values
  for (int k = 0; k < 11; ++k) {
    for (int j = 0; j < 11; ++j) {
      for (int i = 0; i < 16; ++i) {
        const double exact = both.Distance(lattice.Node(i, j, k));
        const float stored = values[lattice.Index(i, j, k)];
        EXPECT_LE(stored, exact);
        EXPECT_NEAR(stored, exact, 1e-7);
      }
    }
  }
}

}  // namespace
}  // namespace placegrasp
