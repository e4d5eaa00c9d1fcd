#include "core/geometry/mesh_report.h"

#include <gtest/gtest.h>

#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

TEST(AnalyseMesh, ClosedBoxHasItsVolumeAndArea) {
  const MeshReport r = AnalyseMesh(BoxMesh({0.1, 0.2, 0.3}));
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_NEAR(r.volume, 0.006, 1e-15);
  EXPECT_NEAR(r.area, 2 * (0.02 + 0.03 + 0.06), 1e-15);
  EXPECT_TRUE(r.Extent().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
}

TEST(AnalyseMesh, CountsBoundaryDegenerateInconsistentAndComponents) {
  TriangleMesh open = BoxMesh({0.1, 0.1, 0.1});
  open.faces.pop_back();  // a hole of one triangle: three boundary edges
  MeshReport r = AnalyseMesh(open);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 3u);

  TriangleMesh flipped = BoxMesh({0.1, 0.1, 0.1});
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  EXPECT_EQ(AnalyseMesh(flipped).inconsistent_edges, 3u);

  TriangleMesh degenerate = BoxMesh({0.1, 0.1, 0.1});
  degenerate.vertices.push_back({0, 0, 0});
  degenerate.vertices.push_back({1, 1, 1});
  degenerate.vertices.push_back({2, 2, 2});  // collinear
  degenerate.faces.emplace_back(8, 9, 10);
  EXPECT_EQ(AnalyseMesh(degenerate).degenerate_faces, 1u);

  TriangleMesh two = BoxMesh({0.1, 0.1, 0.1});
  two.Append(
      BoxMesh({0.1, 0.1, 0.1}).Transformed(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0))));
  EXPECT_EQ(AnalyseMesh(two).components, 2u);
}

TEST(AnalyseMesh, WeldsDuplicatedSeamVertices) {
  TriangleMesh mesh = BoxMesh({0.1, 0.1, 0.1});
  // Duplicate every vertex per face, as loaders do at UV seams.
  TriangleMesh split;
  for (const auto& f : mesh.faces) {
    const int base = static_cast<int>(split.vertices.size());
    for (int k = 0; k < 3; ++k) split.vertices.push_back(mesh.vertices[f[k]]);
    split.faces.emplace_back(base, base + 1, base + 2);
  }
  const MeshReport r = AnalyseMesh(split);
  EXPECT_EQ(r.vertices, 36u);
  EXPECT_EQ(r.welded_vertices, 8u);
  EXPECT_TRUE(r.closed);
}

TEST(CheckMeshPlausible, SaysWhichScaleToSet) {
  const MeshReport millimetres = AnalyseMesh(BoxMesh({117, 93, 81}));
  try {
    CheckMeshPlausible(millimetres, MeshRole::kObject, "mesh 'mug.ply'");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mesh 'mug.ply' spans 117 m, too large for a graspable "
                                         "object; it is probably not in metres: set `scale: "
                                         "0.001`"),
              std::string::npos)
        << e.what();
  }
  const MeshReport centimetres = AnalyseMesh(BoxMesh({11.7, 9.3, 8.1}));
  try {
    CheckMeshPlausible(centimetres, MeshRole::kObject, "m");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("set `scale: 0.01`"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(
      CheckMeshPlausible(AnalyseMesh(BoxMesh({0.117, 0.09, 0.08})), MeshRole::kObject, "m"));
  EXPECT_NO_THROW(
      CheckMeshPlausible(AnalyseMesh(BoxMesh({2, 1, 0.04})), MeshRole::kEnvironment, "m"));
  EXPECT_THROW(CheckMeshPlausible(AnalyseMesh(TriangleMesh{}), MeshRole::kObject, "m"),
               std::invalid_argument);
}

TEST(CheckMeshPlausible, RejectsNanVertices) {
  TriangleMesh mesh = BoxMesh({0.1, 0.1, 0.1});
  mesh.vertices[0].x() = std::nan("");
  EXPECT_THROW(CheckMeshPlausible(AnalyseMesh(mesh), MeshRole::kObject, "m"),
               std::invalid_argument);
}

// One face of a box flipped: closed, but its three edges are traversed the same way by both of
// their faces, and the pseudonormal sign is wrong near that face.
TEST(CheckMeshPlausible, RejectsFlippedFacesAndInwardMeshesButNotForAGripper) {
  TriangleMesh flipped = BoxMesh({0.1, 0.1, 0.1});
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  const MeshReport report = AnalyseMesh(flipped);
  ASSERT_TRUE(report.closed);
  ASSERT_EQ(report.inconsistent_edges, 3u);
  TriangleMesh inward = BoxMesh({0.1, 0.1, 0.1});
  for (auto& face : inward.faces) std::swap(face[1], face[2]);
  for (MeshRole role : {MeshRole::kObject, MeshRole::kEnvironment}) {
    try {
      CheckMeshPlausible(report, role, "mesh 'f.obj'");
      ADD_FAILURE() << "a flipped face was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("mesh 'f.obj' has 3 edges whose two faces"),
                std::string::npos)
          << e.what();
    }
    EXPECT_THROW(CheckMeshPlausible(AnalyseMesh(inward), role, "m"), std::invalid_argument);
  }
  EXPECT_NO_THROW(CheckMeshPlausible(report, MeshRole::kGripper, "m"));
  EXPECT_NO_THROW(CheckMeshPlausible(AnalyseMesh(inward), MeshRole::kGripper, "m"));
}

}  // namespace
}  // namespace placegrasp
