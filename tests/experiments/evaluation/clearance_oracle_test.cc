#include "experiments/evaluation/clearance_oracle.h"

#include <gtest/gtest.h>

#include "experiments/fixtures/scene_building.h"

namespace placegrasp {
namespace {

// A 4 cm cube on the table, to be put on a pedestal 0.3 m away by sliding it in along +x. The
// answers are known by construction.
TaskScenario CubeOnPedestal() {
  TaskScenario s;
  s.task = "cube";
  s.scene.environment = {Box("table", {1.0, 1.0, 0.04}, Translation(0, 0, -0.02)),
                         Box("pedestal", {0.2, 0.2, 0.1}, Translation(0.3, 0, 0.05))};
  s.scene.object.mesh_O = BoxMesh({0.04, 0.04, 0.04});
  s.scene.object.X_WO0 = Translation(0, 0, 0.021);
  s.scene.gripper = GripperGeometry::FromPreset("franka_panda");
  s.nominal = Translation(0.3, 0, 0.121);  // 1 mm above the pedestal
  s.linear.kind = PlacingFactor::Kind::kLinear;
  s.linear.axis = Eigen::Vector3d::UnitY();
  s.linear.lower = -0.01, s.linear.upper = 0.01, s.linear.step = 0.01;
  s.rotation.kind = PlacingFactor::Kind::kRotation;
  s.rotation.axis = Eigen::Vector3d::UnitZ();
  s.rotation.point = s.nominal.translation();
  s.rotation.lower = -0.1, s.rotation.upper = 0.1, s.rotation.step = 0.1;
  s.approach_W = Eigen::Vector3d::UnitX();
  s.approach_distance = 0.1;
  return s;
}

// From above (z_G down), fingers closing along y across the cube, the TCP 1 cm below its top.
Grasp TopGrasp() {
  Grasp g;
  g.X_WG.linear() << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  g.X_WG.translation() = Eigen::Vector3d(0, 0, 0.031);
  g.width = 0.06;
  return g;
}

// A low post on the pedestal, in the cube's way 1 cm before its place, 2 cm from the fingers
// (they close along y).
EnvironmentPart PostInTheWay() {
  return Box("post", {0.01, 0.1, 0.01}, Translation(0.265, 0, 0.105));
}

TEST(ClearanceOracle, ACleanPlacementIsAchievable) {
  const ClearanceOracle oracle(CubeOnPedestal());
  EXPECT_EQ(oracle.placements().size(), 21u * 21u);  // 10× finer in both factors
  const PickTruth pick = oracle.Pick(TopGrasp());
  EXPECT_TRUE(pick.ok) << pick.reason;
  const PlaceTruth place = oracle.Place(TopGrasp());
  EXPECT_TRUE(place.achievable);
  EXPECT_EQ(place.checked, 1);
}

TEST(ClearanceOracle, APlacementThatCollidesOnlyAlongTheApproachIsNot) {
  TaskScenario s = CubeOnPedestal();
  s.scene.environment.push_back(PostInTheWay());
  {
    const ClearanceOracle oracle(s);
    EXPECT_FALSE(oracle.Place(TopGrasp()).achievable);
    for (size_t i = 0; i < oracle.placements().size(); ++i) EXPECT_FALSE(oracle.ObjectFits(i));
  }
  // The same places with a last leg too short to reach the post: the places themselves are free.
  s.approach_distance = 0.004;
  const ClearanceOracle oracle(s);
  EXPECT_TRUE(oracle.Place(TopGrasp()).achievable);
}

TEST(ClearanceOracle, AnObjectThatPenetratesItsSupportIsNotPlaced) {
  TaskScenario s = CubeOnPedestal();
  s.nominal.translation().z() -= 0.005;  // 4 mm into the pedestal
  s.rotation.point = s.nominal.translation();
  const ClearanceOracle oracle(s);
  EXPECT_FALSE(oracle.Place(TopGrasp()).achievable);
  EXPECT_FALSE(oracle.ObjectFits(0));
}

TEST(ClearanceOracle, AGripperThatHitsTheEnvironmentAtTheGoalIsNotPlaced) {
  TaskScenario s = CubeOnPedestal();
  // A roof 2 cm above the cube's top: the cube fits under it, the hand above the cube does not.
  s.scene.environment.push_back(Box("roof", {0.2, 0.2, 0.01}, Translation(0.3, 0, 0.166)));
  const ClearanceOracle oracle(s);
  EXPECT_TRUE(oracle.ObjectFits(0));
  EXPECT_FALSE(oracle.Place(TopGrasp()).achievable);
}

TEST(ClearanceOracle, PickFailuresSayWhy) {
  TaskScenario s = CubeOnPedestal();
  Grasp deep = TopGrasp();
  deep.X_WG.translation().z() = 0.02;  // fingertips in the table, the palm above the cube
  EXPECT_EQ(ClearanceOracle(s).Pick(deep).reason, "collision_at_g0");
  s.scene.environment.push_back(Box("shelf_above", {0.3, 0.3, 0.01}, Translation(0, 0, 0.15)));
  EXPECT_EQ(ClearanceOracle(s).Pick(TopGrasp()).reason, "collision_on_approach");
  Grasp beside = TopGrasp();  // 20 cm off the cube: nothing between the fingers
  beside.X_WG.translation().x() += 0.2;
  EXPECT_EQ(ClearanceOracle(CubeOnPedestal()).Pick(beside).reason, "no_contacts");
}

TEST(ClearanceOracle, ExecutionNoiseCountsTheDrawsThatStillFit) {
  const ClearanceOracle oracle(CubeOnPedestal());
  const PlaceTruth place = oracle.Place(TopGrasp());
  ASSERT_TRUE(place.achievable);
  EXPECT_EQ(oracle.NoiseSuccesses(place, 1e-5, 1e-5, 20, 3), 20);
  // 5 mm per axis against a 1 mm gap: most draws put the cube into its pedestal.
  const int noisy = oracle.NoiseSuccesses(place, 0.005, 0.0, 20, 3);
  EXPECT_LT(noisy, 15);
  EXPECT_EQ(oracle.NoiseSuccesses(PlaceTruth{}, 1e-5, 1e-5, 20, 3), 0);
}

TEST(ClearanceOracle, RejectsBadOptionsAndOpenMeshes) {
  OracleOptions options;
  options.refinement = 0.5;
  EXPECT_THROW(ClearanceOracle(CubeOnPedestal(), options), std::invalid_argument);
  TaskScenario s = CubeOnPedestal();
  s.scene.object.mesh_O.faces.pop_back();
  try {
    ClearanceOracle oracle(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not closed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace placegrasp
