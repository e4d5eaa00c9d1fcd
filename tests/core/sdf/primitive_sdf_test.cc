#include "core/sdf/primitive_sdf.h"

#include <gtest/gtest.h>

#include <random>

#include "test_utilities/gradient_checker.h"

namespace placegrasp {
namespace {

using test::GradientMatches;

// Points closer than this to a kink (edge, medial plane) are skipped by gradient checks, where
// central differences with a 6e-6 step would straddle the kink.
constexpr double kKinkMargin = 1e-4;

TEST(BoxSdf, DistancesAtKnownPoints) {
  const BoxSdf box({0.2, 0.4, 0.6});
  EXPECT_DOUBLE_EQ(box.Distance({0.3, 0, 0}), 0.2);                     // face
  EXPECT_DOUBLE_EQ(box.Distance({0.2, 0.3, 0}), std::hypot(0.1, 0.1));  // edge region
  EXPECT_DOUBLE_EQ(box.Distance({0, 0, 0}), -0.1);                      // deepest: thinnest axis
  EXPECT_DOUBLE_EQ(box.Distance({0.1, 0, 0}), 0.0);                     // on the surface
}

TEST(BoxSdf, GradientMatchesFiniteDifferencesAndIsUnit) {
  const BoxSdf box({0.2, 0.4, 0.6});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q = p.cwiseAbs() - box.half_size();
    // skip points near the medial planes inside and near edges/faces' kinks outside
    Eigen::Vector3d sorted = q;
    std::sort(sorted.data(), sorted.data() + 3);
    if (std::abs(sorted[2] - sorted[1]) < kKinkMargin || (q.array().abs() < kKinkMargin).any()) {
      continue;
    }
    Eigen::Vector3d g;
    box.DistanceAndGradient(p, &g);
    EXPECT_NEAR(g.norm(), 1.0, 1e-12);
    EXPECT_TRUE(GradientMatches(box, p));
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(BoxSdf, DegeneratePointsReturnDocumentedUnitGradients) {
  const BoxSdf box({0.2, 0.2, 0.2});
  Eigen::Vector3d g;
  box.DistanceAndGradient(Eigen::Vector3d::Zero(), &g);  // centre: every face ties
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_DOUBLE_EQ(box.DistanceAndGradient({0.1, 0.05, 0}, &g), 0.0);  // on a face
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(SphereSdf, DistanceGradientAndCentre) {
  const SphereSdf sphere(0.1);
  EXPECT_DOUBLE_EQ(sphere.Distance({0.3, 0, 0}), 0.2);
  EXPECT_DOUBLE_EQ(sphere.Distance({0, 0, 0}), -0.1);
  EXPECT_TRUE(GradientMatches(sphere, {0.05, -0.02, 0.3}));
  EXPECT_TRUE(GradientMatches(sphere, {0.1, 0, 0}));  // on the zero level set
  Eigen::Vector3d g;
  sphere.DistanceAndGradient(Eigen::Vector3d::Zero(), &g);
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(CylinderSdf, DistancesAndGradients) {
  const CylinderSdf cylinder(0.05, 0.4);
  EXPECT_DOUBLE_EQ(cylinder.Distance({0.15, 0, 0}), 0.1);
  EXPECT_DOUBLE_EQ(cylinder.Distance({0, 0, 0.3}), 0.1);
  EXPECT_DOUBLE_EQ(cylinder.Distance({0.08, 0, 0.24}), 0.05);  // rim region
  EXPECT_DOUBLE_EQ(cylinder.Distance({0, 0, 0}), -0.05);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(u(rng) * 0.3, u(rng) * 0.3, u(rng));
    const double radial = std::hypot(p.x(), p.y()) - 0.05, axial = std::abs(p.z()) - 0.2;
    if (std::abs(radial - axial) < kKinkMargin || std::abs(radial) < kKinkMargin ||
        std::abs(axial) < kKinkMargin || std::hypot(p.x(), p.y()) < kKinkMargin) {
      continue;
    }
    EXPECT_TRUE(GradientMatches(cylinder, p));
  }
  Eigen::Vector3d g;
  cylinder.DistanceAndGradient({0, 0, 0.5}, &g);  // on the axis, beyond the cap
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(CapsuleSdf, DistancesAndGradients) {
  const CapsuleSdf capsule(0.05, 0.4);
  EXPECT_DOUBLE_EQ(capsule.Distance({0.15, 0, 0.1}), 0.1);
  EXPECT_DOUBLE_EQ(capsule.Distance({0, 0, 0.35}), 0.1);
  EXPECT_DOUBLE_EQ(capsule.Distance({0, 0, 0.1}), -0.05);
  EXPECT_TRUE(GradientMatches(capsule, {0.03, 0.02, 0.3}));
  EXPECT_TRUE(GradientMatches(capsule, {0.2, -0.1, -0.05}));
  Eigen::Vector3d g;
  capsule.DistanceAndGradient({0, 0, 0.1}, &g);  // on the segment: the medial axis
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(PrimitiveSdf, RejectsNonPositiveDimensions) {
  EXPECT_THROW(BoxSdf({0.1, 0, 0.1}), std::invalid_argument);
  EXPECT_THROW(SphereSdf(-1), std::invalid_argument);
  EXPECT_THROW(CylinderSdf(0.1, std::nan("")), std::invalid_argument);
  EXPECT_THROW(CapsuleSdf(0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
