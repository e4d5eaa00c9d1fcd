#include "core/placement/branch_and_bound.h"

#include <gtest/gtest.h>

#include "core/filter/filter_run.h"
#include "core/grasps/held_grasp.h"
#include "core/scene/grasp_proposals.h"
#include "core/sdf/grid_sdf.h"
#include "experiments/fixtures/default_tasks.h"

namespace placegrasp {
namespace {

// The set's steps scaled by `scale`.
std::vector<double> Steps(const PlacingSet& set, double scale) {
  std::vector<double> steps;
  for (const PlacingFactor& f : set.factors()) steps.push_back(scale * f.step);
  return steps;
}

// How many placements of the set sampled at `steps` the checker finds clear for the grasp.
int ClearSamples(const PlacingSet& set, const std::vector<double>& steps,
                 const ClearanceChecker& checker, const PreparedGripper& gripper,
                 const HeldGrasp& held) {
  int clear = 0;
  for (const Placement& p : set.Sample(steps)) {
    clear += checker.IsClear(gripper, held.GripperAt(p.X_WOf));
  }
  return clear;
}

struct Counts {
  int grasps = 0, feasible = 0, certified = 0, undecided = 0, between_samples = 0,
      between_found = 0;
};

// On the built-in task (the paper's two-pose check, no motions): every grasp certified
// infeasible has no clear pose on a grid 20 times finer than the set's steps (the checker is
// conservative, so a clear pose there would contradict the certificate); every witness clears;
// and every grasp with a clear sample at the set's steps, the search's resolution, is found,
// those whose only clear placements lie between the samples of a coarser grid (none clear at
// four times the steps) among them.
TEST(BranchAndBoundSearch, CertifiesOnlyWhatNoFinerGridFindsAndFindsBetweenSamples) {
  const Scene scene = MugHangingTask();
  const FilterRun run = PrepareFilter(scene, CandidateGrasps(scene), {});
  const BranchAndBoundSearch at_steps(scene.placing_set, run.grid);
  Counts n;
  for (const Grasp& grasp : run.grasps) {
    const PreparedGripper gripper = run.checker->Prepare(grasp.width);
    const HeldGrasp held(scene.object.X_WO0, grasp.X_WG);
    if (!run.checker->IsClear(gripper, grasp.X_WG)) continue;  // the pick check (Eq. 1c)
    ++n.grasps;
    const PickedGrasp picked{grasp, scene.object.X_WO0, *run.checker, gripper};
    const BranchAndBoundDecision d = at_steps.Decide(picked);
    switch (d.verdict) {
      case BranchAndBoundVerdict::kFeasible:
        ++n.feasible;
        EXPECT_TRUE(run.checker->IsClear(gripper, d.outcome.witness->X_WGf));
        EXPECT_TRUE(d.outcome.witness->X_WGf.isApprox(held.GripperAt(d.outcome.witness->X_WOf)));
        break;
      case BranchAndBoundVerdict::kInfeasibleCertified:
        ++n.certified;
        EXPECT_EQ(ClearSamples(scene.placing_set, Steps(scene.placing_set, 0.05), *run.checker,
                               gripper, held),
                  0)
            << "grasp " << grasp.id << " was certified infeasible";
        break;
      case BranchAndBoundVerdict::kUndecidedBelowResolution:
        ++n.undecided;
        break;
    }
    const int clear_at_steps =
        ClearSamples(scene.placing_set, Steps(scene.placing_set, 1), *run.checker, gripper, held);
    if (clear_at_steps > 0) {  // the discrete search at the resolution finds it, so must this
      EXPECT_EQ(d.verdict, BranchAndBoundVerdict::kFeasible) << "grasp " << grasp.id;
    }
    if (clear_at_steps > 0 && ClearSamples(scene.placing_set, Steps(scene.placing_set, 4),
                                           *run.checker, gripper, held) == 0) {
      ++n.between_samples;
      n.between_found += d.verdict == BranchAndBoundVerdict::kFeasible;
    }
  }
  std::cout << n.grasps << " pickable grasps: " << n.feasible << " feasible, " << n.certified
            << " certified infeasible, " << n.undecided << " undecided; " << n.between_samples
            << " clear only between the samples, " << n.between_found << " of them found\n";
  EXPECT_GT(n.feasible, 0);
  EXPECT_GT(n.certified, 0);
  EXPECT_GT(n.between_samples, 0);
  EXPECT_EQ(n.between_found, n.between_samples);
}

TEST(BranchAndBoundSearch, RefusesPoseListsAndBadResolutions) {
  const Scene scene = MugHangingTask();
  EXPECT_THROW(BranchAndBoundSearch(PlacingSet::Discrete({Eigen::Isometry3d::Identity()}), nullptr),
               std::invalid_argument);
  const FilterRun run = PrepareFilter(scene, {}, {});
  EXPECT_THROW(BranchAndBoundSearch(scene.placing_set, run.exact_field, {0.01}),
               std::invalid_argument);
  EXPECT_THROW(BranchAndBoundSearch(scene.placing_set, run.exact_field, {0.01, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(BranchAndBoundSearch(scene.placing_set, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
