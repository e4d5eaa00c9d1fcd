#include "core/grasps/part_labels.h"

#include <gtest/gtest.h>

#include "core/geometry/mesh_io.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

// Labels follow the procedural mug's construction: the handle's centre line (away from where it
// joins the body) is `handle`; the wall's midline is rim near the top, body in the middle; the
// bottom's centre is `bottom`.
TEST(MugPart, MatchesTheProceduralMugsConstruction) {
  const MugParameters m;
  const MugFrame frame = ProceduralMugFrame(m);
  const double cx = m.radius - 0.5 * m.wall;
  for (double degrees = -60; degrees <= 60; degrees += 10) {
    const double phi = degrees * M_PI / 180;
    const Eigen::Vector3d on_handle(cx + m.handle_radius * std::cos(phi), 0,
                                    m.handle_height + m.handle_radius * std::sin(phi));
    EXPECT_EQ(MugPart(frame, on_handle), "handle") << degrees;
  }
  for (double angle = 0; angle < 2 * M_PI; angle += 0.5) {
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const auto wall = [&](double z) { return Eigen::Vector3d(cx * dir.x(), cx * dir.y(), z); };
    EXPECT_EQ(MugPart(frame, wall(m.height - 0.005)), "rim");
    EXPECT_EQ(MugPart(frame, wall(0.5 * m.height)), "body");
  }
  EXPECT_EQ(MugPart(frame, Eigen::Vector3d(0, 0, 0.003)), "bottom");
  EXPECT_EQ(MugPart(frame, Eigen::Vector3d(0.01, 0, 0.04)), "body");
}

TEST(EstimateMugFrame, RecoversTheProceduralMug) {
  const MugParameters m;
  const MugFrame frame = EstimateMugFrame(MugMesh(m));
  EXPECT_LT(frame.base.head<2>().norm(), 0.002);
  EXPECT_NEAR(frame.base.z(), 0.0, 1e-9);
  EXPECT_NEAR(frame.height, m.height, 1e-9);
  EXPECT_NEAR(frame.body_radius, m.radius, 0.004);
}

TEST(EstimateMugFrame, FindsTheBodyOfTheScannedMugs) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  for (const char* file : {"ycb/025_mug/nontextured.ply",
                           "google_scanned_objects/ACE_Coffee_Mug_Kristen_16_oz_cup/model.obj",
                           "google_scanned_objects/Room_Essentials_Mug_White_Yellow/model.obj"}) {
    const TriangleMesh mesh = LoadMesh(data + "/meshes/" + file);
    const MugFrame frame = EstimateMugFrame(mesh);
    RecordProperty(file, std::to_string(frame.body_radius));
    // These bodies are 8 to 9 cm across; their handles reach some 3 cm beyond.
    EXPECT_GT(frame.body_radius, 0.035) << file;
    EXPECT_LT(frame.body_radius, 0.05) << file;
  }
}

TEST(ConnectorPart, TopWithinThirtyDegreesOfTheInsertionAxis) {
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_EQ(ConnectorPart(down, down), "top");
  const double tilt = 29 * M_PI / 180;
  EXPECT_EQ(ConnectorPart(Eigen::Vector3d(std::sin(tilt), 0, -std::cos(tilt)), down), "top");
  const double wide = 31 * M_PI / 180;
  EXPECT_EQ(ConnectorPart(Eigen::Vector3d(std::sin(wide), 0, -std::cos(wide)), down), "side");
  EXPECT_EQ(ConnectorPart(Eigen::Vector3d(1, 0, 0), down), "side");
}

}  // namespace
}  // namespace placegrasp
