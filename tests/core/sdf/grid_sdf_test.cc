#include "core/sdf/grid_sdf.h"

#include <gtest/gtest.h>

#include <mutex>
#include <random>
#include <regex>

#include "core/geometry/procedural_meshes.h"
#include "core/sdf/composite_sdf.h"
#include "core/sdf/mesh_sdf.h"
#include "core/sdf/primitive_sdf.h"
#include "test_utilities/gradient_checker.h"

namespace placegrasp {
namespace {

std::shared_ptr<const SignedDistanceField> TwoBoxes() {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  a.translation() = Eigen::Vector3d(-0.05, 0, 0);
  b.translation() = Eigen::Vector3d(0.06, 0.02, 0.01);
  b.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  return std::make_shared<UnionSdf>(std::vector<std::shared_ptr<const SignedDistanceField>>{
      std::make_shared<PosedSdf>(std::make_shared<BoxSdf>(Eigen::Vector3d(0.04, 0.1, 0.05)), a),
      std::make_shared<PosedSdf>(std::make_shared<SphereSdf>(0.03), b)});
}

const Eigen::AlignedBox3d kRegion(Eigen::Vector3d(-0.12, -0.1, -0.08),
                                  Eigen::Vector3d(0.13, 0.1, 0.09));

// Bound G: interpolated − (√3/2)h ≤ exact, and the interpolation is within that bound above
// or a float rounding below (values are exact inside the band, which covers the region here).
TEST(GridSdf, InterpolationErrorWithinItsStatedBound) {
  const auto source = TwoBoxes();
  for (double voxel : {0.004, 0.0025}) {
    const auto grid = GridSdf::Build(source, kRegion, voxel, kDefaultGridMaxBytes, 1.0);
    EXPECT_DOUBLE_EQ(grid->InterpolationErrorBound(), 0.5 * std::sqrt(3.0) * voxel);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(0, 1);
    double worst_over = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d p =
          kRegion.min() + kRegion.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      ASSERT_TRUE(grid->Contains(p));
      const double over = grid->Distance(p) - source->Distance(p);
      worst_over = std::max(worst_over, over);
      ASSERT_LE(over, grid->InterpolationErrorBound()) << p.transpose();
    }
    EXPECT_GT(worst_over, 0.0);  // the bound is not vacuous: interpolation does overshoot
  }
}

TEST(GridSdf, NodeValuesAreExactAndNeverAboveTheField) {
  const auto source = TwoBoxes();
  const auto grid = GridSdf::Build(source, kRegion, 0.005, kDefaultGridMaxBytes, 1.0);
  const GridLattice& l = grid->lattice();
  for (int k = 0; k < l.dims.z(); k += 3) {
    for (int j = 0; j < l.dims.y(); j += 3) {
      for (int i = 0; i < l.dims.x() - 1; i += 3) {
        const Eigen::Vector3d node = l.Node(i, j, k);
        EXPECT_LE(grid->Distance(node), source->Distance(node) + 1e-12);
        EXPECT_NEAR(grid->Distance(node), source->Distance(node), 1e-7);
      }
    }
  }
}

// Beyond the exact band the stored values are lower bounds, so bound G still holds.
TEST(GridSdf, LowerBoundsBeyondTheBandKeepTheBound) {
  const auto source = TwoBoxes();
  const auto grid = GridSdf::Build(source, kRegion, 0.004, kDefaultGridMaxBytes, 0.01);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p =
        kRegion.min() + kRegion.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const double exact = source->Distance(p);
    ASSERT_LE(grid->Distance(p) - grid->InterpolationErrorBound(), exact) << p.transpose();
    if (std::abs(exact) < 0.005) {  // well inside the band: as accurate as a full grid
      ASSERT_LE(std::abs(grid->Distance(p) - exact), 2 * grid->InterpolationErrorBound());
    }
  }
}

// Bound G the other way (UpperBound): never below the source, which never falls below the
// truth (a union of exact parts), with a narrow band so that cells beyond it ask the source;
// within the band, at most a voxel bound and a float above the interpolation.
TEST(GridSdf, UpperBoundNeverFallsBelowTheSource) {
  const auto source = TwoBoxes();
  ASSERT_TRUE(source->DistanceIsUpperBound());
  const auto grid = GridSdf::Build(source, kRegion, 0.004, kDefaultGridMaxBytes, 0.01);
  EXPECT_FALSE(grid->DistanceIsUpperBound());  // its values are lower bounds
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  int in_band = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p =
        kRegion.min() + kRegion.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const double upper = grid->UpperBound(p), exact = source->Distance(p);
    ASSERT_GE(upper, exact) << p.transpose();
    if (upper != exact) {
      ++in_band;
      EXPECT_LE(upper - grid->Distance(p), grid->InterpolationErrorBound() + 1e-8);
    }
  }
  EXPECT_GT(in_band, 1000);
}

// The constant of bound G: max over a cell of Σ w_k |n_k − p| is (√3/2)h, at the centre.
TEST(GridSdf, WeightedCornerDistanceIsLargestAtTheCellCentre) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int s = 0; s < 200000; ++s) {
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1, (c >> 1) & 1, (c >> 2) & 1);
      double w = 1;
      for (int a = 0; a < 3; ++a) w *= corner[a] ? t[a] : 1 - t[a];
      sum += w * (corner - t).norm();
    }
    worst = std::max(worst, sum);
  }
  EXPECT_LE(worst, 0.5 * std::sqrt(3.0) + 1e-12);
  EXPECT_GT(worst, 0.5 * std::sqrt(3.0) - 1e-3);
}

TEST(GridSdf, GradientOfTheInterpolantMatchesFiniteDifferences) {
  const auto grid = GridSdf::Build(TwoBoxes(), kRegion, 0.005, kDefaultGridMaxBytes, 1.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> cell(0.05, 0.95);  // away from cell faces (kinks)
  for (int s = 0; s < 300; ++s) {
    const Eigen::Vector3i node(rng() % 40 + 2, rng() % 30 + 2, rng() % 25 + 2);
    const Eigen::Vector3d p = grid->lattice().Node(node.x(), node.y(), node.z()) +
                              0.005 * Eigen::Vector3d(cell(rng), cell(rng), cell(rng));
    EXPECT_TRUE(test::GradientMatches(*grid, p));
  }
}

TEST(GridSdf, OutsideTheGridTheExactSourceAnswers) {
  const auto source = TwoBoxes();
  const auto grid = GridSdf::Build(source, kRegion, 0.005);
  const Eigen::Vector3d outside(0.5, -0.3, 0.2);
  EXPECT_FALSE(grid->Contains(outside));
  EXPECT_DOUBLE_EQ(grid->Distance(outside), source->Distance(outside));
  EXPECT_DOUBLE_EQ(grid->ErrorBound(outside), 0.0);
}

TEST(GridSdf, RefusesAGridOverTheMemoryCapNamingBytesAndAVoxelThatFits) {
  const Eigen::AlignedBox3d big(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1.0));
  try {
    GridSdf::Build(TwoBoxes(), big, 0.001, size_t{100} << 20);
    FAIL() << "built a 4 GB grid under a 100 MB cap";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("needs 4012"), std::string::npos) << message;
    std::smatch match;
    ASSERT_TRUE(std::regex_search(message, match, std::regex("sdf: \\{voxel: ([0-9.]+)\\}")))
        << message;
    const double suggested = std::stod(match[1]);
    EXPECT_GT(suggested, 0.001);
    // The suggested voxel really fits.
    const auto fitted = GridSdf::Build(TwoBoxes(), big, suggested, size_t{100} << 20, 0.0);
    EXPECT_LE(fitted->MemoryBytes(), size_t{100} << 20);
  }
}

TEST(GridSdf, RejectsBadVoxelAndRegion) {
  EXPECT_THROW(GridSdf::Build(TwoBoxes(), kRegion, 0.0), std::invalid_argument);
  EXPECT_THROW(GridSdf::Build(TwoBoxes(), kRegion, std::nan("")), std::invalid_argument);
  EXPECT_THROW(GridSdf::Build(TwoBoxes(), Eigen::AlignedBox3d(), 0.01), std::invalid_argument);
}

TEST(GridSdf, BuildsFromAMeshField) {
  const auto mesh = std::make_shared<MeshSdf>(MugMesh(MugParameters{}), "mug");
  Eigen::AlignedBox3d region = mesh->Bounds();
  region.min().array() -= 0.01;
  region.max().array() += 0.01;
  const auto grid = GridSdf::Build(mesh, region, 0.003);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p =
        region.min() + region.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    ASSERT_LE(grid->Distance(p) - grid->InterpolationErrorBound(), mesh->Distance(p));
  }
}

}  // namespace
}  // namespace placegrasp

namespace placegrasp {
namespace {

// The build reports every node of every part exactly once, ending at the total.
TEST(GridSdf, BuildReportsItsProgressUpToTheTotal) {
  const auto field =
      std::make_shared<UnionSdf>(std::vector<std::shared_ptr<const SignedDistanceField>>{
          std::make_shared<BoxSdf>(Eigen::Vector3d(0.1, 0.2, 0.3)),
          std::make_shared<SphereSdf>(0.05), std::make_shared<SphereSdf>(0.02)});
  std::mutex mutex;
  long last_total = 0, reports = 0, largest = 0;
  const auto grid = GridSdf::Build(
      field, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.2), Eigen::Vector3d::Constant(0.2)),
      0.01, kDefaultGridMaxBytes, kDefaultExactBand, [&](long done, long total) {
        std::lock_guard<std::mutex> lock(mutex);
        last_total = total;
        largest = std::max(largest, done);
        ++reports;
      });
  const long nodes = static_cast<long>(grid->lattice().NodeCount());
  EXPECT_EQ(last_total, 3 * nodes);
  EXPECT_EQ(largest, 3 * nodes);
  EXPECT_GT(reports, 3);
}

}  // namespace
}  // namespace placegrasp
