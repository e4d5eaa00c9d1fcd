#include "core/scene/grasp_proposals.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "core/geometry/procedural_meshes.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

SceneObject ProceduralMug() {
  SceneObject object;
  object.procedural_mug = MugParameters{};
  object.mesh_O = MugMesh(*object.procedural_mug);
  object.kind = ObjectKind::kMug;
  object.X_WO0 = test::Translation(0.3, -0.1, 0.0);
  return object;
}

TEST(LooksLikeMug, OpenContainersDoSolidPartsDoNot) {
  EXPECT_TRUE(LooksLikeMug(MugMesh(MugParameters{})));
  EXPECT_FALSE(LooksLikeMug(BoxMesh({0.03, 0.05, 0.02})));
  EXPECT_FALSE(LooksLikeMug(CylinderMesh(0.04, 0.1)));
}

// Both detectors on the procedural mug: every grasp labelled, as its construction says (the
// exact frame), with handle and rim among them.
TEST(ProposeGrasps, LabelsEveryGraspOfAMug) {
  const SceneObject mug = ProceduralMug();
  for (const char* detector : {"multiview", "antipodal"}) {
    GraspSource source;
    source.detector = detector;
    source.count = 150;
    const auto grasps = ProposeGrasps(mug, GripperGeometry{}, source);
    ASSERT_FALSE(grasps.empty()) << detector;
    const MugFrame frame = ProceduralMugFrame(*mug.procedural_mug);
    std::set<std::string> parts;
    for (const Grasp& g : grasps) {
      EXPECT_EQ(g.part, MugPart(frame, (mug.X_WO0.inverse() * g.X_WG).translation())) << detector;
      parts.insert(g.part);
    }
    EXPECT_TRUE(parts.count("handle")) << detector;
    EXPECT_TRUE(parts.count("rim")) << detector;
  }
}

TEST(ProposeGrasps, RefusesAGraspsFileWithNoGrasps) {
  test::TemporaryDirectory dir;
  GraspSource source;
  source.file = dir.File("none.json");
  std::ofstream(source.file) << R"({"frame": "world", "grasps": []})";
  try {
    ProposeGrasps(ProceduralMug(), GripperGeometry{}, source);
    ADD_FAILURE() << "an empty grasps file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("none.json' holds no grasps"), std::string::npos)
        << e.what();
  }
}

TEST(LabelGraspParts, ConnectorsByApproachAgainstTheInsertionAxis) {
  SceneObject connector;
  connector.kind = ObjectKind::kConnector;
  connector.insertion_axis_O = -Eigen::Vector3d::UnitZ();
  Grasp down, side, given;
  down.X_WG.linear() << Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 0, 0),
      Eigen::Vector3d(0, 0, -1);  // approach −z, as the connector goes in
  side.X_WG.linear() << Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0),
      Eigen::Vector3d(-1, 0, 0);
  given.part = "kept";
  std::vector<Grasp> grasps = {down, side, given};
  LabelGraspParts(connector, &grasps);
  EXPECT_EQ(grasps[0].part, "top");
  EXPECT_EQ(grasps[1].part, "side");
  EXPECT_EQ(grasps[2].part, "kept");
}

TEST(LabelGraspParts, AStatedMugFrameWinsOverTheEstimate) {
  SceneObject object = ProceduralMug();
  object.procedural_mug.reset();
  MugFrame stated;
  stated.height = 1.0, stated.body_radius = 0.5;  // everything near the axis is low body
  object.mug_frame = stated;
  Grasp g;
  g.X_WG = object.X_WO0 * test::Translation(0.01, 0, 0.5);
  std::vector<Grasp> grasps = {g};
  LabelGraspParts(object, &grasps);
  EXPECT_EQ(grasps[0].part, "body");
}

}  // namespace
}  // namespace placegrasp
