#include "core/geometry/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/geometry/mesh_report.h"
#include "core/geometry/procedural_meshes.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

TEST(LoadMesh, ReadsBackAWrittenPlyWithColours) {
  test::TemporaryDirectory dir;
  TriangleMesh box = BoxMesh({0.1, 0.2, 0.3});
  box.Paint({1.0f, 0.0f, 0.0f});
  WritePly(box, dir.File("box.ply"));
  const MeshReport r = AnalyseMesh(LoadMesh(dir.File("box.ply")));
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.volume, 0.006, 1e-7);  // PLY stores floats
  std::ifstream in(dir.File("box.ply"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("property uchar red"), std::string::npos);
  EXPECT_NE(text.find(" 255 0 0 255"), std::string::npos);  // colours as the header declares
}

TEST(LoadMesh, ErrorsNameTheFile) {
  test::TemporaryDirectory dir;
  try {
    LoadMesh(dir.File("missing.obj"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing.obj' does not exist"), std::string::npos);
  }
  std::ofstream(dir.File("garbage.stl")) << "this is not a mesh";
  EXPECT_THROW(LoadMesh(dir.File("garbage.stl")), std::invalid_argument);
  std::ofstream(dir.File("empty.obj")) << "# no faces\nv 0 0 0\n";
  EXPECT_THROW(LoadMesh(dir.File("empty.obj")), std::invalid_argument);
}

// Extents as SOURCES.md states them (file coordinates, COLLADA node transforms applied, Z-up
// kept), for every format the shared set ships.
TEST(LoadMesh, ReadsTheSharedMeshesInTheirOwnCoordinates) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  struct Case {
    const char* file;
    Eigen::Vector3d extent;
    size_t triangles;
  };
  const Case cases[] = {
      {"ycb/025_mug/nontextured.ply", {0.117, 0.09313, 0.0813}, 16384},
      {"ndf_robot/simple_rack.obj", {0.1951, 0.1143, 0.3874}, 1368},
      {"franka_ros/hand_collision.stl", {0.06325, 0.2044, 0.09189}, 200},
      {"franka_ros/hand_visual.dae", {0.06304, 0.2045, 0.09195}, 7078},
      {"dave/m_to_f_plug/Electrical-Plug.dae", {1.851, 2.853, 1.12}, 1966},
  };
  for (const Case& c : cases) {
    const TriangleMesh mesh = LoadMesh(data + "/meshes/" + c.file);
    EXPECT_EQ(mesh.faces.size(), c.triangles) << c.file;
    EXPECT_TRUE(mesh.Bounds().sizes().isApprox(c.extent, 2e-3))
        << c.file << ": " << mesh.Bounds().sizes().transpose();
  }
}

}  // namespace
}  // namespace placegrasp
