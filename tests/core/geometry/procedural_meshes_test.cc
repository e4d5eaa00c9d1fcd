#include "core/geometry/procedural_meshes.h"

#include <gtest/gtest.h>

#include "core/geometry/mesh_report.h"

namespace placegrasp {
namespace {

void ExpectClosedAndOutward(const TriangleMesh& mesh, const char* what) {
  const MeshReport r = AnalyseMesh(mesh);
  EXPECT_TRUE(r.closed) << what;
  EXPECT_EQ(r.nonmanifold_edges, 0u) << what;
  EXPECT_EQ(r.inconsistent_edges, 0u) << what;
  EXPECT_EQ(r.degenerate_faces, 0u) << what;
  EXPECT_GT(r.volume, 0) << what;
}

TEST(ProceduralMeshes, PrimitivesAreClosedOutwardAndOfTheRightVolume) {
  const int n = 64;
  ExpectClosedAndOutward(BoxMesh({0.1, 0.2, 0.3}), "box");
  ExpectClosedAndOutward(CylinderMesh(0.05, 0.2, n), "cylinder");
  ExpectClosedAndOutward(SphereMesh(0.1, n), "sphere");
  ExpectClosedAndOutward(CapsuleMesh(0.05, 0.2, n), "capsule");
  // An inscribed n-gon prism has volume (n/2)·sin(2π/n)·r²·L.
  EXPECT_NEAR(AnalyseMesh(CylinderMesh(0.05, 0.2, n)).volume,
              0.5 * n * std::sin(2 * M_PI / n) * 0.05 * 0.05 * 0.2, 1e-12);
  EXPECT_NEAR(AnalyseMesh(SphereMesh(0.1, n)).volume, 4.0 / 3 * M_PI * 1e-3, 2e-5);
}

TEST(MugMesh, BodyAndHandleAreClosedAndSizedAsAsked) {
  const MugParameters mug;
  const TriangleMesh mesh = MugMesh(mug);
  const MeshReport r = AnalyseMesh(mesh);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.components, 2u);  // body, handle (overlapping, as a union)
  EXPECT_NEAR(r.bounds.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(r.bounds.max().z(), mug.height, 1e-12);
  EXPECT_NEAR(r.bounds.max().x(),
              mug.radius - 0.5 * mug.wall + mug.handle_radius + 0.5 * mug.handle_thickness, 1e-9);
}

TEST(MugMesh, RejectsInconsistentParameters) {
  MugParameters thick;
  thick.wall = 0.05;
  EXPECT_THROW(MugMesh(thick), std::invalid_argument);
  MugParameters high_handle;
  high_handle.handle_height = 0.09;
  EXPECT_THROW(MugMesh(high_handle), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
