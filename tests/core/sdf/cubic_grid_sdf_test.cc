#include "core/sdf/cubic_grid_sdf.h"

#include <gtest/gtest.h>

#include <random>

#include "core/sdf/composite_sdf.h"
#include "core/sdf/primitive_sdf.h"
#include "test_utilities/gradient_checker.h"

namespace placegrasp {
namespace {

// A box (edges and corners: only 1-Lipschitz) and a sphere (smooth).
std::shared_ptr<const SignedDistanceField> BoxAndSphere() {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  a.translation() = Eigen::Vector3d(-0.04, 0, 0);
  a.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  b.translation() = Eigen::Vector3d(0.06, 0.01, 0.0);
  return std::make_shared<UnionSdf>(std::vector<std::shared_ptr<const SignedDistanceField>>{
      std::make_shared<PosedSdf>(std::make_shared<BoxSdf>(Eigen::Vector3d(0.04, 0.08, 0.05)), a),
      std::make_shared<PosedSdf>(std::make_shared<SphereSdf>(0.03), b)});
}

const Eigen::AlignedBox3d kRegion(Eigen::Vector3d(-0.1, -0.08, -0.07),
                                  Eigen::Vector3d(0.11, 0.08, 0.07));

Eigen::Vector3d RandomPoint(std::mt19937* rng, const Eigen::AlignedBox3d& box) {
  std::uniform_real_distribution<double> u(0, 1);
  return box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(u(*rng), u(*rng), u(*rng)));
}

TEST(CubicGridSdf, ReproducesNodeValuesAndStaysWithinItsErrorBound) {
  const auto source = BoxAndSphere();
  const double voxel = 0.004;
  const auto grid = GridSdf::Build(source, kRegion, voxel, kDefaultGridMaxBytes, 1.0);
  const CubicGridSdf cubic(grid);
  const GridLattice& l = grid->lattice();
  for (int k = 1; k < l.dims.z() - 1; k += 4) {
    for (int j = 1; j < l.dims.y() - 1; j += 4) {
      for (int i = 1; i < l.dims.x() - 2; i += 4) {
        EXPECT_NEAR(cubic.Distance(l.Node(i, j, k)), grid->Distance(l.Node(i, j, k)), 1e-9);
      }
    }
  }
  std::mt19937 rng(21);
  double worst = 0, worst_trilinear = 0, mean = 0;
  const int n = 20000;
  for (int s = 0; s < n; ++s) {
    const Eigen::Vector3d p = RandomPoint(&rng, kRegion);
    const double error = std::abs(cubic.Distance(p) - source->Distance(p));
    ASSERT_LE(error, cubic.ErrorBound(p)) << p.transpose();
    EXPECT_DOUBLE_EQ(cubic.ErrorBound(p), kCubicErrorFactor * voxel);  // band covers the region
    worst = std::max(worst, error);
    worst_trilinear = std::max(worst_trilinear, std::abs(grid->Distance(p) - source->Distance(p)));
    mean += error / n;
  }
  // On this field the cubic is far more accurate than its worst-case bound, on average better
  // than a tenth of a voxel.
  EXPECT_LT(mean, 0.1 * voxel);
  RecordProperty("worst_cubic_error_over_h", std::to_string(worst / voxel));
  RecordProperty("worst_trilinear_error_over_h", std::to_string(worst_trilinear / voxel));
}

TEST(CubicGridSdf, BeyondTheExactBandTheLargerBoundHolds) {
  const auto source = BoxAndSphere();
  const double voxel = 0.004;
  const auto grid = GridSdf::Build(source, kRegion, voxel, kDefaultGridMaxBytes, 0.012);
  const CubicGridSdf cubic(grid);
  std::mt19937 rng(22);
  bool saw_far = false;
  for (int s = 0; s < 20000; ++s) {
    const Eigen::Vector3d p = RandomPoint(&rng, kRegion);
    // ErrorBound is one-sided (how far the value may exceed the field): lower bounds at the
    // nodes can pull the value far below the field, never far above it.
    ASSERT_LE(cubic.Distance(p) - source->Distance(p), cubic.ErrorBound(p)) << p.transpose();
    saw_far |= cubic.ErrorBound(p) > kCubicErrorFactor * voxel;
  }
  EXPECT_TRUE(saw_far);
}

// The cubic's third derivative is O(|∇f|/h²) (4e4 /m² at h = 5 mm), so central differences at
// step 6e-6 carry up to ~1e-6 truncation error inside a cell, and at nodes and faces, where the
// second derivative jumps, O(step · jump) ~ 1e-4. A wrong term is off by O(1).
constexpr double kCubicGradientTolerance = 1e-3;

TEST(CubicGridSdf, GradientMatchesFiniteDifferencesEverywhereInTheGrid) {
  const auto grid = GridSdf::Build(BoxAndSphere(), kRegion, 0.005, kDefaultGridMaxBytes, 1.0);
  const CubicGridSdf cubic(grid);
  std::mt19937 rng(23);
  Eigen::AlignedBox3d inner = kRegion;
  inner.min().array() += 0.01;
  inner.max().array() -= 0.01;
  for (int s = 0; s < 300; ++s) {
    EXPECT_TRUE(test::GradientMatches(cubic, RandomPoint(&rng, inner), kCubicGradientTolerance));
  }
  // On cell faces and nodes too: the interpolant is C1 there (trilinear is not).
  const GridLattice& l = grid->lattice();
  for (int s = 0; s < 100; ++s) {
    const Eigen::Vector3d node = l.Node(rng() % 30 + 3, rng() % 25 + 3, rng() % 20 + 3);
    EXPECT_TRUE(test::GradientMatches(cubic, node, kCubicGradientTolerance));
    EXPECT_TRUE(test::GradientMatches(cubic, node + Eigen::Vector3d(0.5 * l.voxel, 0, 0),
                                      kCubicGradientTolerance));
  }
}

TEST(CubicGridSdf, GradientIsContinuousAcrossCellFacesWhereTrilinearJumps) {
  const auto grid = GridSdf::Build(BoxAndSphere(), kRegion, 0.005, kDefaultGridMaxBytes, 1.0);
  const CubicGridSdf cubic(grid);
  const Eigen::Vector3d face =
      grid->lattice().Node(30, 15, 14) + Eigen::Vector3d(0, 0.0021, 0.0033);
  const Eigen::Vector3d dx(1e-9, 0, 0);
  Eigen::Vector3d below, above, tri_below, tri_above;
  cubic.DistanceAndGradient(face - dx, &below);
  cubic.DistanceAndGradient(face + dx, &above);
  grid->DistanceAndGradient(face - dx, &tri_below);
  grid->DistanceAndGradient(face + dx, &tri_above);
  EXPECT_LT((above - below).norm(), 1e-5);
  EXPECT_GT((tri_above - tri_below).norm(), 1e-3);  // the sphere's curvature makes it jump
}

TEST(CubicGridSdf, OutsideTheGridTheExactSourceAnswers) {
  const auto source = BoxAndSphere();
  const CubicGridSdf cubic(GridSdf::Build(source, kRegion, 0.005));
  const Eigen::Vector3d outside(0.4, 0.3, -0.2);
  EXPECT_DOUBLE_EQ(cubic.Distance(outside), source->Distance(outside));
  EXPECT_DOUBLE_EQ(cubic.ErrorBound(outside), 0.0);
}

}  // namespace
}  // namespace placegrasp
