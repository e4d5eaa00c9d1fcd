#include "experiments/task_scenarios.h"

#include <gtest/gtest.h>

#include "core/exact_clearance.h"
#include "core/mesh_report.h"
#include "core/pose.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

bool SamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).norm() == 0;
}

TEST(TaskScenarios, EachIsTheSameForItsSeedAndChangesWithIt) {
  for (const std::string& task : PaperTaskNames()) {
    const TaskScenario a = MakeTaskScenario(task, 2, 7), b = MakeTaskScenario(task, 2, 7);
    const TaskScenario c = MakeTaskScenario(task, 3, 7), d = MakeTaskScenario(task, 2, 8);
    ASSERT_EQ(a.scene.environment.size(), b.scene.environment.size()) << task;
    for (size_t i = 0; i < a.scene.environment.size(); ++i) {
      EXPECT_TRUE(SamePose(a.scene.environment[i].X_WP, b.scene.environment[i].X_WP)) << task;
    }
    EXPECT_TRUE(SamePose(a.nominal, b.nominal));
    EXPECT_TRUE(SamePose(a.scene.object.X_WO0, b.scene.object.X_WO0));
    EXPECT_EQ(a.scene.grasps.seed, b.scene.grasps.seed);
    EXPECT_FALSE(SamePose(a.scene.object.X_WO0, c.scene.object.X_WO0)) << task;
    EXPECT_FALSE(SamePose(a.scene.object.X_WO0, d.scene.object.X_WO0)) << task;
  }
}

// Valid scenes: rigid poses, a closed object, valid factors, and the object free at x0 and at
// the nominal placement (1 mm from its support), by FCL.
TEST(TaskScenarios, EveryScenarioIsAValidSceneWithTheObjectFreeAtBothEnds) {
  for (const std::string& task : PaperTaskNames()) {
    for (int index = 0; index < 5; ++index) {
      const TaskScenario s = MakeTaskScenario(task, index, 1);
      const std::string what = task + " " + std::to_string(index);
      EXPECT_NO_THROW(CheckRigidTransform(s.scene.object.X_WO0, what));
      EXPECT_NO_THROW(CheckRigidTransform(s.nominal, what));
      for (const EnvironmentPart& part : s.scene.environment) {
        EXPECT_NO_THROW(CheckRigidTransform(part.X_WP, what + " " + part.name));
      }
      EXPECT_NO_THROW(s.linear.Validate(what));
      EXPECT_NO_THROW(s.rotation.Validate(what));
      EXPECT_TRUE(AnalyseMesh(s.scene.object.mesh_O).closed) << what;
      EXPECT_NEAR(s.approach_W.norm(), 1.0, 1e-12);
      const ExactClearance environment(s.scene.environment);
      const ExactClearance::Body object(s.scene.object.mesh_O, what);
      EXPECT_FALSE(environment.BodyCollides(object, s.nominal)) << what;
      EXPECT_NEAR(environment.BodyDistance(object, s.nominal), 0.001, 2e-4) << what;
      EXPECT_FALSE(environment.BodyCollides(object, s.scene.object.X_WO0)) << what;
      EXPECT_EQ(s.scene.placing_set.dimension(), 2);
    }
  }
}

// The real-mesh variants: the object free at x0 and at its nominal placement, near its support
// (1 mm by construction; the YCB config's nominal leaves 0.6 mm, the Factory peg's 56 µm is its
// loose fit in the hole), and valid factors.
TEST(TaskScenarios, RealMeshVariantsAreValidScenes) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const RealMeshSources real{data, std::string(PLACEGRASP_SOURCE_DIR) +
                                       "/experiments/configs/ycb_mug_ndf_rack.yaml"};
  for (const std::string& task : PaperTaskNames()) {
    for (int index = 0; index < 2; ++index) {
      const TaskScenario s = MakeTaskScenario(task, index, 1, 10, &real);
      const std::string what = task + " " + std::to_string(index);
      EXPECT_EQ(s.description.rfind("real: ", 0), 0u) << s.description;
      EXPECT_NO_THROW(s.linear.Validate(what));
      EXPECT_NO_THROW(s.rotation.Validate(what));
      const ExactClearance environment(s.scene.environment);
      const ExactClearance::Body object(s.scene.object.mesh_O, what);
      const double placed = environment.BodyDistance(object, s.nominal);
      EXPECT_GT(placed, 0) << what;
      EXPECT_LT(placed, 0.0025) << what;
      EXPECT_FALSE(environment.BodyCollides(object, s.scene.object.X_WO0)) << what;
    }
  }
}

TEST(TaskScenarios, PlacingSetsOfEachKind) {
  const TaskScenario s = MakeTaskScenario("mug-hanging", 0, 1);
  EXPECT_EQ(ScenarioPlacingSet(s, PlacingSetKind::kLinear).dimension(), 1);
  EXPECT_EQ(ScenarioPlacingSet(s, PlacingSetKind::kLinear).factors()[0].kind,
            PlacingFactor::Kind::kLinear);
  EXPECT_EQ(ScenarioPlacingSet(s, PlacingSetKind::kRotation).factors()[0].kind,
            PlacingFactor::Kind::kRotation);
  const PlacingSet demo = ScenarioPlacingSet(s, PlacingSetKind::kDemonstrations);
  ASSERT_FALSE(demo.parametrised());
  ASSERT_EQ(demo.poses().size(), 5u);
  // Noisy, but near the set: within a few σ of the nominal's neighbourhood.
  for (const auto& pose : demo.poses()) {
    EXPECT_TRUE(IsRigidTransform(pose));
    EXPECT_LT((pose.translation() - s.nominal.translation()).norm(), 0.1);
  }
  // Without noise every demonstration lies in LxR: turning about and sliding along the peg keep
  // the object's origin at its distance from the peg's axis.
  const PlacingSet exact = ScenarioPlacingSet(s, PlacingSetKind::kDemonstrations, 5, 0, 0);
  const auto from_axis = [&](const Eigen::Isometry3d& pose) {
    const Eigen::Vector3d r = pose.translation() - s.rotation.point;
    return (r - r.dot(s.rotation.axis) * s.rotation.axis).norm();
  };
  for (const auto& pose : exact.poses()) {
    EXPECT_NEAR(from_axis(pose), from_axis(s.nominal), 1e-9);
  }
  double moved = 0;
  for (size_t i = 0; i < demo.poses().size(); ++i) {
    moved = std::max(moved, std::abs(from_axis(demo.poses()[i]) - from_axis(exact.poses()[i])));
  }
  EXPECT_GT(moved, 1e-4);  // the noise is there
  for (const char* name : {"L", "R", "LxR", "demo"}) {
    EXPECT_STREQ(ToString(PlacingSetKindFromString(name)), name);
  }
  EXPECT_THROW(PlacingSetKindFromString("LR"), std::invalid_argument);
}

TEST(TaskScenarios, UnknownTasksAndNegativeIndicesAreRefused) {
  try {
    MakeTaskScenario("mug-juggling", 0, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "unknown task 'mug-juggling'; use mug-hanging, mug-placing or connector-insertion");
  }
  EXPECT_THROW(MakeTaskScenario("mug-hanging", -1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
