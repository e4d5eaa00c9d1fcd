#include "core/filter/filter_run.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/filter/result_json.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/invalid_field.h"
#include "test_utilities/discrete_run.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

// The hand-made task of filter_grasps_test.cc, this time through scene and grasp files.
TEST(FilterRun, HandMadeSceneFromFilesGivesTheKnownVerdicts) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("grasps.json")) << R"({"frame": "world", "grasps": [
    {"pose": {"xyz": [0, 0, 0]}, "width": 0.04, "quality": 0.9},
    {"pose": {"xyz": [0, -0.2, 0]}, "width": 0.04, "quality": 0.5},
    {"pose": {"xyz": [0.5, 0, 0]}, "width": 0.04, "quality": 0.95},
    {"pose": {"xyz": [0, -0.1, 0]}, "width": 0.04, "quality": 0.7}]})";
  std::ofstream(dir.File("scene.yaml")) << R"(object:
  procedural: {type: mug}
  pose: {xyz: [0, 0, 0]}
environment:
  - {name: bar, box: {size: [2.0, 0.004, 0.004]}, pose: {xyz: [0, 0.325, 0.5]}}
  - {name: pick_block, box: {size: [0.05, 0.05, 0.02]}, pose: {xyz: [0.5, 0, -0.045]}}
  - {name: blocker, box: {size: [0.2525, 0.06, 0.02]}, pose: {xyz: [-0.07375, 0.2, 0.5]}}
placing_set:
  nominal: {xyz: [0, 0.3, 0.5]}
  factors: [{linear: {axis: [1, 0, 0], range: [-0.2, 0.2], step: 0.005}}]
gripper: {preset: generic}
d_safe: 0.005
grasps: {file: grasps.json}
)";
  const Scene scene = LoadScene(dir.File("scene.yaml"));
  const FilterRun run = test::RunDiscreteFilter(scene, CandidateGrasps(scene));
  ASSERT_EQ(run.filter.decisions.size(), 4u);
  EXPECT_EQ(run.filter.decisions[0].verdict, GraspVerdict::kNoFeasiblePlacement);
  EXPECT_EQ(run.filter.decisions[1].verdict, GraspVerdict::kOk);
  EXPECT_EQ(run.filter.decisions[2].verdict, GraspVerdict::kPickCollision);
  EXPECT_EQ(run.filter.decisions[3].verdict, GraspVerdict::kOk);
  EXPECT_EQ(run.filter.selected, 3);
  ASSERT_NE(run.grid, nullptr);

  const nlohmann::json result = ResultToJson(scene, run);
  EXPECT_EQ(result["selected"]["id"], 3);
  EXPECT_EQ(result["mode"], "conservative");
  EXPECT_EQ(result["counts"]["feasible"], 2);
  EXPECT_EQ(result["grasps"][2]["reason"], "pick_collision");
  EXPECT_EQ(result["grasps"][0]["reason"], "no_feasible_placement");
  EXPECT_EQ(result["method"], "discrete");
  EXPECT_EQ(result["grasps"][3]["search"]["status"], "feasible");
  EXPECT_FALSE(result["grasps"][2].contains("search"));  // a pick collision is not searched
  EXPECT_TRUE(result["grasps"][3].contains("witness"));
  EXPECT_FALSE(result["grasps"][0].contains("witness"));

  // Overrides: a d_safe of 0.2 m rejects every grasp; a coarser step samples fewer placements.
  FilterSettings strict;
  strict.d_safe = 0.2;
  const FilterRun none = test::RunDiscreteFilter(scene, CandidateGrasps(scene), strict);
  EXPECT_EQ(none.filter.selected, -1);
  FilterSettings coarse;
  coarse.step_linear = 0.1;
  EXPECT_EQ(test::RunDiscreteFilter(scene, CandidateGrasps(scene), coarse).placements.size(), 5u);
  FilterSettings bad;
  bad.step_linear = 0.0;
  EXPECT_THROW(test::RunDiscreteFilter(scene, CandidateGrasps(scene), bad), std::invalid_argument);
  try {
    bad.Validate();
  } catch (const InvalidField& e) {
    EXPECT_EQ(e.field(), "step_linear");  // the field, for each front end to word as its own
    EXPECT_STREQ(e.what(), "step_linear must be positive, got 0");
  }
}

// The real-mesh config (YCB mug on the NDF rack) loads and runs; paths inside it are relative
// to the repository layout, so with PLACEGRASP_DATA elsewhere it is rewritten to point there.
TEST(FilterRun, RealMeshConfigRuns) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const test::TemporaryDirectory dir;
  Scene scene = test::LoadRealMeshConfig(data, dir);
  scene.grasps.count = 40;  // enough to exercise the pipeline; the CLI runs the full config
  const FilterRun run = test::RunDiscreteFilter(scene, CandidateGrasps(scene));
  EXPECT_GE(run.grasps.size(), 10u);
  EXPECT_EQ(run.placements.size(), 9u * 9u);
  long decided = 0;
  for (const auto& d : run.filter.decisions) decided += d.pick_clearance == d.pick_clearance;
  EXPECT_EQ(decided, static_cast<long>(run.grasps.size()));
}

}  // namespace
}  // namespace placegrasp
