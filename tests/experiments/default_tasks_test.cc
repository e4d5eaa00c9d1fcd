#include "experiments/default_tasks.h"

#include <gtest/gtest.h>

#include "core/grasp_proposals.h"
#include "core/task_filter.h"

namespace placegrasp {
namespace {

// The demo task must show the paper's point: placing constraints reject a visible share of
// grasps that are fine at pick time, and some grasps survive.
TEST(MugHangingTask, PlacingConstraintsRejectAVisibleShareOfPickableGrasps) {
  const Scene scene = MugHangingTask();
  const TaskFilterRun run = RunTaskFilter(scene, CandidateGrasps(scene), TaskFilterOptions{});
  ASSERT_EQ(run.grasps.size(), 200u);
  long feasible = 0, placing_rejected = 0;
  for (const auto& d : run.filter.decisions) {
    feasible += d.verdict == GraspVerdict::kOk;
    placing_rejected += d.verdict == GraspVerdict::kNoFeasiblePlacement;
  }
  EXPECT_GE(placing_rejected, 20) << "placing constraints should reject ≥ 10% of grasps";
  EXPECT_GE(feasible, 20);
  EXPECT_GE(run.filter.selected, 0);
}

TEST(DefaultTask, UnknownNamesListTheKnownOnes) {
  try {
    DefaultTask("mug-juggling");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown task 'mug-juggling'; known tasks: mug-hanging");
  }
}

}  // namespace
}  // namespace placegrasp
