#include "core/sensing/surface_reconstruction.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/mesh_report.h"
#include "core/sdf/mesh_sdf.h"

namespace placegrasp {
namespace {

constexpr double kRadius = 0.05;
// Reconstruction error allowed on a densely sampled sphere: a small fraction of the 3 mm cell.
constexpr double kRadiusTolerance = 0.001;

PointCloud SampledSphere(int count, bool normals) {
  std::mt19937 rng(2);
  std::normal_distribution<double> gauss;
  PointCloud cloud;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    cloud.points.push_back(Eigen::Vector3d(0.3, -0.1, 0.2) + kRadius * n);
    if (normals) cloud.normals.push_back(n);
  }
  return cloud;
}

void ExpectSphere(const TriangleMesh& mesh) {
  ASSERT_FALSE(mesh.faces.empty());
  const MeshReport report = AnalyseMesh(mesh);
  EXPECT_TRUE(report.closed);
  // Flat facets cut inside the sphere: a few per cent of its volume.
  const double volume = 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  EXPECT_NEAR(report.volume, volume, 0.05 * volume);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    EXPECT_NEAR((v - Eigen::Vector3d(0.3, -0.1, 0.2)).norm(), kRadius, kRadiusTolerance);
  }
}

TEST(ReconstructSurface, ASampledSphereComesBackWithinToleranceOfItsRadius) {
  PoissonReport report;
  const TriangleMesh mesh =
      ReconstructSurface(SampledSphere(20000, true), PoissonOptions(), "sphere", &report);
  ExpectSphere(mesh);
  EXPECT_LT(report.used_points, 20000u);  // thinned to the cell
  EXPECT_FALSE(report.estimated_normals);
  EXPECT_GT(report.solve_seconds, 0);
}

TEST(ReconstructSurface, CholmodAndTheIterativeSolverAgree) {
  const PointCloud cloud = SampledSphere(8000, true);
  PoissonOptions options;
  options.solver = PoissonSolver::kCholmod;
  const TriangleMesh direct = ReconstructSurface(cloud, options, "sphere");
  options.solver = PoissonSolver::kIterative;
  const TriangleMesh iterative = ReconstructSurface(cloud, options, "sphere");
  const MeshSdf other(iterative, "iterative");
  // Both solve the same system, and each mesh lies within the mesher's distance bound
  // (0.375 spacing, about 1 mm here) of the same level set: vertices within twice that.
  const double tolerance = 2 * 0.375 * 0.003;
  for (const Eigen::Vector3d& v : direct.vertices) {
    EXPECT_NEAR(other.Distance(v), 0.0, tolerance);
  }
  EXPECT_NEAR(AnalyseMesh(direct).volume, AnalyseMesh(iterative).volume,
              0.01 * AnalyseMesh(direct).volume);
}

TEST(ReconstructSurface, EstimatesAndOrientsMissingNormals) {
  PoissonReport report;
  const TriangleMesh mesh =
      ReconstructSurface(SampledSphere(20000, false), PoissonOptions(), "sphere", &report);
  EXPECT_TRUE(report.estimated_normals);
  // The tree orients every normal alike, inward or outward: the surface is the sphere either way.
  for (const Eigen::Vector3d& v : mesh.vertices) {
    EXPECT_NEAR((v - Eigen::Vector3d(0.3, -0.1, 0.2)).norm(), kRadius, kRadiusTolerance);
  }
}

TEST(ReconstructSurface, RefusesTooFewPointsAndBadOptions) {
  EXPECT_THROW(ReconstructSurface(SampledSphere(5, true), PoissonOptions(), "tiny"),
               std::invalid_argument);
  PointCloud flat;
  for (int i = 0; i < 400; ++i) {
    flat.points.emplace_back(0.01 * (i % 20), 0.01 * (i / 20), 0.3);
    flat.normals.push_back(Eigen::Vector3d::UnitZ());
  }
  try {
    ReconstructSurface(flat, PoissonOptions(), "the table");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the table lies in one plane"), std::string::npos)
        << e.what();
  }
  PoissonOptions options;
  options.cell = -1;
  EXPECT_THROW(ReconstructSurface(SampledSphere(100, true), options, "x"), std::invalid_argument);
  EXPECT_EQ(PoissonSolverFromString("cholmod"), PoissonSolver::kCholmod);
  EXPECT_THROW(PoissonSolverFromString("lu"), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
