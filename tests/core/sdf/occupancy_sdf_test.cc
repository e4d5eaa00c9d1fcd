#include "core/sdf/occupancy_sdf.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/mesh_report.h"

namespace placegrasp {
namespace {

GridLattice Lattice(const Eigen::Vector3i& dims, double h) {
  GridLattice lattice;
  lattice.origin = Eigen::Vector3d(0.01, -0.02, 0.03);
  lattice.voxel = h;
  lattice.dims = dims;
  return lattice;
}

// Exact signed distance to a union of cubes, by brute force over the cubes: outside, the
// distance to the nearest cube; inside, minus the distance to the nearest free cube (a free
// cube shares the boundary), or to the lattice's outer faces.
double ExactVoxelSetDistance(const GridLattice& lattice, const std::vector<std::uint8_t>& occupied,
                             const Eigen::Vector3d& p) {
  const auto to_cube = [&](int i, int j, int k) {
    const Eigen::Vector3d c = lattice.Node(i, j, k);
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * lattice.voxel);
    return (p - p.cwiseMax(c - half).cwiseMin(c + half)).norm();
  };
  double to_occupied = 1e9, to_free = 1e9;
  for (int k = 0; k < lattice.dims.z(); ++k) {
    for (int j = 0; j < lattice.dims.y(); ++j) {
      for (int i = 0; i < lattice.dims.x(); ++i) {
        const double d = to_cube(i, j, k);
        (occupied[lattice.Index(i, j, k)] ? to_occupied : to_free) =
            std::min(occupied[lattice.Index(i, j, k)] ? to_occupied : to_free, d);
      }
    }
  }
  if (to_occupied > 0) return to_occupied;
  const Eigen::Vector3d lo = lattice.origin - Eigen::Vector3d::Constant(0.5 * lattice.voxel);
  const Eigen::Vector3d hi = lo + lattice.voxel * lattice.dims.cast<double>();
  const double to_outside = std::min((p - lo).minCoeff(), (hi - p).minCoeff());
  return -std::min(to_free, to_outside);
}

// The bound of occupancy_sdf.h: value − ErrorBound ≤ exact ≤ value + slack, on random voxel sets,
// inside the lattice and beyond it.
TEST(OccupancySdf, NeverExceedsTheVoxelSetsDistanceByMoreThanItsBound) {
  std::mt19937 rng(11);
  const double h = 0.01;
  const GridLattice lattice = Lattice({8, 7, 6}, h);
  std::uniform_real_distribution<double> u(0, 1);
  double tightest = 1e9;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<std::uint8_t> occupied(lattice.NodeCount());
    for (auto& o : occupied) o = u(rng) < 0.15 * (trial + 1) / 3.0;
    occupied[lattice.Index(3, 3, 3)] = 1;
    const OccupancySdf field(lattice, occupied);
    EXPECT_NEAR(field.ErrorBound(Eigen::Vector3d::Zero()), (std::sqrt(3.0) - 0.5) * h, 1e-12);
    Eigen::AlignedBox3d around = lattice.Box();
    around.min().array() -= 3 * h;
    around.max().array() += 3 * h;
    for (int s = 0; s < 400; ++s) {
      const Eigen::Vector3d p =
          around.min() + around.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      const double exact = ExactVoxelSetDistance(lattice, occupied, p);
      const double lower = field.LowerBound(p);
      ASSERT_LE(lower, exact + 1e-9) << "at " << p.transpose() << " trial " << trial;
      tightest = std::min(tightest, exact - lower);
    }
  }
  EXPECT_LT(tightest, (std::sqrt(3.0) - 0.5) * h);  // the bound is not vacuous
}

TEST(OccupancySdf, FindsItsPiecesAndClosesItsSurface) {
  const GridLattice lattice = Lattice({6, 4, 4}, 0.01);
  std::vector<std::uint8_t> occupied(lattice.NodeCount());
  occupied[lattice.Index(1, 1, 1)] = occupied[lattice.Index(2, 1, 1)] = 1;  // one piece
  occupied[lattice.Index(4, 2, 2)] = 1;                                     // another
  const OccupancySdf field(lattice, occupied);
  EXPECT_EQ(field.OccupiedCount(), 3u);
  ASSERT_EQ(field.RepresentativePoints().size(), 2u);
  for (const Eigen::Vector3d& p : field.RepresentativePoints()) EXPECT_LT(field.Distance(p), 0);
  const TriangleMesh mesh = field.BoundaryMesh();
  EXPECT_EQ(mesh.faces.size(), 2u * (10 + 6));  // a 2-voxel bar has 10 faces, a cube 6
  const MeshReport report = AnalyseMesh(mesh);
  EXPECT_TRUE(report.closed);
  EXPECT_NEAR(report.volume, 3 * 1e-6, 1e-12);  // outward faces give a positive volume
  EXPECT_THROW(OccupancySdf(lattice, std::vector<std::uint8_t>(lattice.NodeCount())),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
