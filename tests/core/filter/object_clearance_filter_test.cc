#include <gtest/gtest.h>

#include "core/filter/result_json.h"
#include "core/placement/exact_clearance.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"
#include "test_utilities/discrete_run.h"

namespace placegrasp {
namespace {

// The built-in hanging task with its turn about the peg widened to nearly a full circle, so
// that the mug's body swings into the rack post and the other mug at some placements.
Scene WideHangingTask() {
  Scene scene = MugHangingTask();
  std::vector<PlacingFactor> factors = scene.placing_set.factors();
  for (PlacingFactor& f : factors) {
    if (f.kind == PlacingFactor::Kind::kRotation) f.lower = -3.1, f.upper = 3.1;
  }
  scene.placing_set = PlacingSet::Parametrised(scene.placing_set.nominal(), factors);
  return scene;
}

// With object clearance on, every placement where the mug comes within the margin of a part
// other than its support (FCL's exact distance) is blocked, and the filter's witnesses are
// among the others; the support is excepted by default.
TEST(FilterObjectClearance, BlocksEveryPlacementWhereTheObjectMeetsThePartsButItsSupport) {
  const Scene scene = WideHangingTask();
  FilterSettings settings;
  settings.object_margin = 0.001;  // turns it on
  const FilterRun run = test::RunDiscreteFilter(scene, CandidateGrasps(scene), settings);
  ASSERT_TRUE(run.object);
  EXPECT_EQ(run.object->settings().except, std::vector<std::string>{"rack_peg"});
  std::vector<EnvironmentPart> checked;
  for (const EnvironmentPart& part : scene.environment) {
    if (part.name != "rack_peg") checked.push_back(part);
  }
  const ExactClearance exact(checked);
  const ExactClearance::Body mug(scene.object.mesh_O, "mug");
  const double margin = run.object->settings().margin;
  int meeting = 0, blocked = 0;
  for (size_t i = 0; i < run.placements.size(); ++i) {
    blocked += !run.object_at_placements[i].clear;
    if (exact.BodyDistance(mug, run.placements[i].X_WOf) >= margin) continue;
    ++meeting;
    EXPECT_FALSE(run.object_at_placements[i].clear) << "placement " << i;
  }
  EXPECT_GT(meeting, 20) << "the widened turn should swing the mug into the rack";
  EXPECT_GE(blocked, meeting);
  int witnesses = 0;
  for (const GraspDecision& d : run.filter.decisions) {
    if (!d.witness()) continue;
    ++witnesses;
    EXPECT_TRUE(run.object_at_placements[d.witness()->placement_index].clear);
    EXPECT_GE(d.witness()->object_clearance, margin);
    EXPECT_GE(d.witness()->object_leg_clearance, margin);
  }
  EXPECT_GT(witnesses, 0);
  const nlohmann::json json = ResultToJson(scene, run);
  EXPECT_EQ(json["object_clearance"]["blocked_placements"], blocked);
  EXPECT_EQ(json["object_clearance"]["except"], nlohmann::json({"rack_peg"}));

  // Off (the default), nothing is checked and the result says so.
  const FilterRun off = test::RunDiscreteFilter(scene, CandidateGrasps(scene));
  EXPECT_FALSE(off.object);
  EXPECT_EQ(ResultToJson(scene, off)["object_clearance"], "off");
}

TEST(FilterObjectClearance, RefusesAnExceptionThatNamesNoPartOrEveryPart) {
  Scene scene = MugHangingTask();
  scene.object_clearance.check = true;
  scene.object_clearance.except = std::vector<std::string>{"shelf"};
  EXPECT_THROW(PrepareFilter(scene, {}, {}), InvalidField);
  std::vector<std::string> all;
  for (const EnvironmentPart& part : scene.environment) all.push_back(part.name);
  scene.object_clearance.except = all;
  try {
    PrepareFilter(scene, {}, {});
    ADD_FAILURE() << "excepting every part was accepted";
  } catch (const InvalidField& e) {
    EXPECT_NE(std::string(e.what()).find("leaves no environment part"), std::string::npos);
  }
  FilterSettings negative;
  negative.object_margin = -0.001;
  EXPECT_THROW(PrepareFilter(MugHangingTask(), {}, negative), InvalidField);
  FilterSettings both;  // a margin turns it on: with `off` the two disagree
  both.object_clearance = false, both.object_margin = 0.001;
  EXPECT_THROW(PrepareFilter(MugHangingTask(), {}, both), InvalidField);
  Scene untasked = MugHangingTask();  // no task: no support to except by default
  untasked.task.reset();
  untasked.object_clearance.check = true;
  try {
    PrepareFilter(untasked, {}, {});
    ADD_FAILURE() << "object clearance without a support was accepted";
  } catch (const InvalidField& e) {
    EXPECT_EQ(e.field(), "object_clearance.except");
  }
}

}  // namespace
}  // namespace placegrasp
