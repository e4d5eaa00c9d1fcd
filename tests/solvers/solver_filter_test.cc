#include "solvers/solver_filter.h"

#include <gtest/gtest.h>

#include "core/grasp_proposals.h"
#include "experiments/default_tasks.h"
#include "solvers/solver_comparison.h"
#include "solvers/solver_registry.h"

namespace placegrasp {
namespace {

// The discrete backend behind the solver interface is the paper's filter: the same decision for
// every grasp as the core's RunDiscreteFilter at the same steps.
TEST(SolverFilter, DiscreteBackendDecidesLikeTheCoreFilter) {
  const Scene scene = DefaultTask("mug-hanging");
  const TaskFilterRun run = RunTaskFilter(scene, CandidateGrasps(scene), TaskFilterOptions{});
  const auto solver = MakePlacementSolver("discrete", OptionsForRun("discrete", {}, run.steps));
  const DiscreteFilterResult solved =
      RunSolverFilter(run.grasps, scene.placing_set, scene.object.X_WO0, *run.checker,
                      SolverFieldFor(run, SolverField::kCubic), *solver);
  ASSERT_EQ(solved.decisions.size(), run.filter.decisions.size());
  for (size_t i = 0; i < solved.decisions.size(); ++i) {
    EXPECT_EQ(solved.decisions[i].verdict, run.filter.decisions[i].verdict) << i;
    if (solved.decisions[i].witness) {
      EXPECT_TRUE(
          solved.decisions[i].witness->theta.isApprox(run.filter.decisions[i].witness->theta));
    }
  }
  EXPECT_EQ(solved.selected, run.filter.selected);
}

// Every method's feasible answers pass the independent re-check, and a continuous method never
// claims more than the verification allows; the reference is at least as good as the coarse
// discrete search.
TEST(SolverComparison, NoMethodClaimsAFalseFeasiblePlacement) {
  const Scene scene = DefaultTask("mug-hanging");
  std::vector<Grasp> grasps = CandidateGrasps(scene);
  grasps.resize(60);
  const TaskFilterRun run = PrepareTaskFilter(scene, grasps, TaskFilterOptions{});
  ComparisonOptions options;
  options.methods = {"discrete", "nlopt-slsqp", "ceres", "hybrid"};
  const ComparisonResult result = CompareMethods(scene, run, options);
  ASSERT_EQ(result.summaries.size(), 4u);
  EXPECT_EQ(result.per_grasp.size(), 4u * 60);
  for (const MethodSummary& m : result.summaries) {
    EXPECT_EQ(m.false_feasible, 0) << m.method;
    EXPECT_EQ(m.grasps, 60) << m.method;
    EXPECT_EQ(m.agree_with_reference + m.missed + m.extra, m.grasps) << m.method;
  }
  EXPECT_EQ(result.summaries[0].extra, 0);  // the reference's samples contain the coarse ones
  EXPECT_GE(result.reference.feasible_count, result.summaries[0].feasible);
}

// The hybrid checks its seeds as the discrete search checks placements, so it finds every grasp
// that the discrete search at the seeds' steps finds.
TEST(SolverFilter, HybridIsNeverWorseThanTheDiscreteSearchAtItsSeedSteps) {
  const Scene scene = DefaultTask("mug-hanging");
  const TaskFilterRun run = PrepareTaskFilter(scene, CandidateGrasps(scene), TaskFilterOptions{});
  const auto field = SolverFieldFor(run, SolverField::kCubic);
  const auto hybrid = MakePlacementSolver("hybrid", OptionsForRun("hybrid", {}, run.steps));
  SolverOptions coarse;
  for (double s : run.steps) coarse.discrete_steps.push_back(2 * s);
  const auto discrete = MakePlacementSolver("discrete", coarse);
  const auto a = RunSolverFilter(run.grasps, scene.placing_set, scene.object.X_WO0, *run.checker,
                                 field, *discrete);
  const auto b = RunSolverFilter(run.grasps, scene.placing_set, scene.object.X_WO0, *run.checker,
                                 field, *hybrid);
  for (size_t i = 0; i < run.grasps.size(); ++i) {
    if (a.decisions[i].feasible()) {
      EXPECT_TRUE(b.decisions[i].feasible()) << "grasp " << i;
    }
  }
}

TEST(SolverFilter, AContinuousMethodNeedsAParametrisedSet) {
  Scene scene = DefaultTask("mug-hanging");
  std::vector<Grasp> grasps = CandidateGrasps(scene);
  grasps.resize(3);
  const TaskFilterRun run = PrepareTaskFilter(scene, grasps, TaskFilterOptions{});
  const PlacingSet poses = PlacingSet::Discrete({scene.object.X_WO0});
  EXPECT_THROW(RunSolverFilter(run.grasps, poses, scene.object.X_WO0, *run.checker, run.exact_field,
                               *MakePlacementSolver("ceres")),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
