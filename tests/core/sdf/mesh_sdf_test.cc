#include "core/sdf/mesh_sdf.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/mesh_io.h"
#include "core/geometry/procedural_meshes.h"
#include "core/sdf/primitive_sdf.h"
#include "test_utilities/gradient_checker.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

Eigen::Vector3d RandomPoint(std::mt19937& rng, const Eigen::AlignedBox3d& box, double margin) {
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3d lo = box.min().array() - margin, size = box.sizes().array() + 2 * margin;
  return lo + size.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
}

// A triangulated box is the box exactly, so the mesh field must equal the analytic one outside
// and inside (the pseudonormal sign and the CGAL closest point are then both right).
TEST(MeshSdf, EqualsTheAnalyticBoxEverywhere) {
  const Eigen::Vector3d size(0.2, 0.1, 0.3);
  const MeshSdf mesh(BoxMesh(size), "box");
  const BoxSdf box(size);
  std::mt19937 rng(3);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p = RandomPoint(rng, box.Bounds(), 0.1);
    ASSERT_NEAR(mesh.Distance(p), box.Distance(p), 1e-12) << "at " << p.transpose();
  }
  // Points exactly on vertices, edges and faces: distance 0.
  EXPECT_NEAR(mesh.Distance(0.5 * size), 0, 1e-15);
  EXPECT_NEAR(mesh.Distance({0.1, 0.05, 0}), 0, 1e-15);
}

// Only a closed mesh's distance is exact, so only it gives upper bounds (cell_bound.h, K4).
TEST(MeshSdf, OnlyAClosedMeshGivesUpperBounds) {
  const TriangleMesh closed = BoxMesh(Eigen::Vector3d(0.2, 0.1, 0.3));
  TriangleMesh open = closed;
  open.faces.pop_back();
  const MeshSdf whole(closed, "box"), holed(open, "open box");
  const Eigen::Vector3d p(0.3, 0.0, 0.0);
  EXPECT_TRUE(whole.DistanceIsUpperBound());
  EXPECT_DOUBLE_EQ(whole.UpperBound(p), whole.Distance(p));
  EXPECT_FALSE(holed.DistanceIsUpperBound());
  EXPECT_EQ(holed.UpperBound(p), std::numeric_limits<double>::infinity());
}

// The tessellated cylinder lies inside the true one; its distances differ from the analytic
// field by at most the sagitta r(1 − cos(π/n)).
TEST(MeshSdf, TessellatedCylinderWithinItsSagitta) {
  const double radius = 0.05, length = 0.2;
  const int segments = 64;
  const MeshSdf mesh(CylinderMesh(radius, length, segments), "cylinder");
  const CylinderSdf cylinder(radius, length);
  const double sagitta = radius * (1 - std::cos(M_PI / segments));
  std::mt19937 rng(4);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p = RandomPoint(rng, cylinder.Bounds(), 0.05);
    ASSERT_NEAR(mesh.Distance(p), cylinder.Distance(p), sagitta + 1e-12) << p.transpose();
  }
}

TEST(MeshSdf, GradientIsFiniteDifferenceConsistentAndUnit) {
  const MeshSdf mesh(SphereMesh(0.1, 24), "sphere");
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = RandomPoint(rng, mesh.Bounds(), 0.1);
    if (std::abs(mesh.Distance(p)) < 1e-3) continue;  // at the surface the sign flips
    Eigen::Vector3d g;
    mesh.DistanceAndGradient(p, &g);
    EXPECT_NEAR(g.norm(), 1.0, 1e-12);
    // The field is smooth away from the surface except on medial surfaces; tolerate those by
    // requiring agreement on most points.
    if (!test::GradientMatches(mesh, p, 1e-5)) ADD_FAILURE_AT(__FILE__, __LINE__) << p.transpose();
  }
}

TEST(MeshSdf, OnTheSurfaceTheGradientIsThePseudonormal) {
  const MeshSdf mesh(BoxMesh({0.2, 0.2, 0.2}), "box");
  Eigen::Vector3d g;
  EXPECT_NEAR(mesh.DistanceAndGradient({0.1, 0.0, 0.03}, &g), 0, 1e-15);
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  mesh.DistanceAndGradient({0.1, 0.1, 0.1}, &g);  // a corner: the angle-weighted mean
  EXPECT_TRUE(g.isApprox(Eigen::Vector3d::Ones().normalized(), 1e-12));
}

TEST(MeshSdf, FirstHitFindsTheOppositeWall) {
  const MeshSdf mesh(BoxMesh({0.2, 0.1, 0.3}), "box");
  const auto hit = mesh.FirstHit({0.0, 0.0, 0.0}, Eigen::Vector3d::UnitX(), 1.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 0.1, 1e-12);
  EXPECT_TRUE(hit->normal.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(mesh.FirstHit({0.0, 0.0, 0.0}, Eigen::Vector3d::UnitX(), 0.05).has_value());
}

TEST(MeshSdf, RejectsAnInvertedClosedMesh) {
  TriangleMesh inverted = BoxMesh({0.1, 0.1, 0.1});
  for (auto& f : inverted.faces) std::swap(f[1], f[2]);
  EXPECT_THROW(MeshSdf(inverted, "inverted box"), std::invalid_argument);
}

// The pseudonormal sign agrees with ray parity, the classical inside test, on every shared real
// mesh we use as environment or object, closed or not (the Factory hole has cracks).
TEST(MeshSdf, SignAgreesWithRayParityOnRealMeshes) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  for (const char* file : {"ycb/025_mug/nontextured.ply",
                           "google_scanned_objects/ACE_Coffee_Mug_Kristen_16_oz_cup/model.obj",
                           "google_scanned_objects/Room_Essentials_Mug_White_Yellow/model.obj",
                           "ndf_robot/simple_rack.obj", "ndf_robot/shelf_back.obj",
                           "isaacgymenvs_factory/factory_round_hole_8mm_subdiv_3x.obj",
                           "isaacgymenvs_factory/factory_round_peg_8mm_loose.obj"}) {
    const MeshSdf mesh(LoadMesh(data + "/meshes/" + file), file);
    std::mt19937 rng(6);
    int disagreements = 0, inside = 0;
    const int n = 3000;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = RandomPoint(rng, mesh.Bounds(), 0.01);
      const bool parity = mesh.IsInsideByRayParity(p);
      inside += parity;
      disagreements += (mesh.Distance(p) < 0) != parity;
    }
    EXPECT_EQ(disagreements, 0) << file;
    EXPECT_GT(inside, 0) << file << ": no sampled point inside; the test would be vacuous";
  }
}

// |signed distance| equals CGAL's own closest-point distance (a second code path).
TEST(MeshSdf, MagnitudeEqualsCgalClosestPointDistance) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const MeshSdf mesh(LoadMesh(data + "/meshes/ndf_robot/simple_rack.obj"), "rack");
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = RandomPoint(rng, mesh.Bounds(), 0.05);
    ASSERT_NEAR(std::abs(mesh.Distance(p)), mesh.UnsignedDistance(p), 1e-12);
  }
}

}  // namespace
}  // namespace placegrasp
