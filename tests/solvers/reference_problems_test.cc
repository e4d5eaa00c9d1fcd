// Every backend on the shared reference problems (test_utilities/reference_problems.h): the
// feasible answers lie in the hand-computed interval, infeasible problems are never reported
// feasible. Backends that were not built are skipped with a message.
#include "test_utilities/reference_problems.h"

#include <gtest/gtest.h>

#include "solvers/solver_registry.h"

namespace placegrasp {
namespace {

class EveryBackend : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<PlacementSolver> Solver(const std::vector<double>& fine_steps) {
    SolverOptions options;
    // The discrete search needs a step finer than the feasible interval to be a fair entrant.
    if (GetParam() == "discrete") options.discrete_steps = fine_steps;
    auto solver = MakePlacementSolver(GetParam(), options);
    return solver;
  }
};

TEST_P(EveryBackend, FindsAPlacementInsideTheHandComputedInterval) {
  for (bool rotation : {false, true}) {
    const auto reference = test::MakeSlotProblem("slot", 0.06, rotation);
    ASSERT_TRUE(reference->feasible);
    const auto solver =
        Solver(rotation ? std::vector<double>{0.05, 0.0025} : std::vector<double>{0.0025});
    if (!solver->available()) GTEST_SKIP() << solver->unavailable_reason();
    const PlacementProblem problem = reference->Problem();
    const SolverResult result = solver->Solve(problem);
    ASSERT_TRUE(result.feasible()) << GetParam() << " (rotation " << rotation
                                   << "): " << ToString(result.status) << ": " << result.message;
    // Verified by the conservative checker, so the exact clearance (the hand formula) clears.
    EXPECT_GE(reference->ExactClearance(result.theta), reference->d_safe)
        << FormatTheta(result.theta);
    EXPECT_GE(result.clearance, reference->d_safe);
    EXPECT_GT(result.sdf_evaluations, 0);
    EXPECT_GT(result.iterations, 0);
  }
}

TEST_P(EveryBackend, NeverReportsAnInfeasibleProblemFeasible) {
  for (bool rotation : {false, true}) {
    // The gap is narrower than the palm plus 2·d_safe: no placement is clear.
    const auto reference = test::MakeSlotProblem("narrow slot", 0.035, rotation);
    ASSERT_FALSE(reference->feasible);
    const auto solver =
        Solver(rotation ? std::vector<double>{0.05, 0.0025} : std::vector<double>{0.0025});
    if (!solver->available()) GTEST_SKIP() << solver->unavailable_reason();
    const PlacementProblem problem = reference->Problem();
    const SolverResult result = solver->Solve(problem);
    EXPECT_FALSE(result.feasible()) << GetParam() << ": " << result.message;
    EXPECT_NE(result.status, SolverStatus::kFeasible);
  }
}

TEST_P(EveryBackend, EveryObjectiveEndsInsideTheInterval) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  const auto solver = Solver({0.0025});
  if (!solver->available()) GTEST_SKIP() << solver->unavailable_reason();
  for (auto objective : {PlacementObjective::kFeasibility, PlacementObjective::kMaxMargin,
                         PlacementObjective::kClosestToPreferred}) {
    PlacementProblemOptions options;
    options.objective = objective;
    const PlacementProblem problem = reference->Problem(options);
    const SolverResult result = solver->Solve(problem);
    ASSERT_TRUE(result.feasible()) << ToString(objective) << ": " << result.message;
    EXPECT_GE(reference->ExactClearance(result.theta), reference->d_safe);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, EveryBackend, ::testing::ValuesIn(PlacementSolverNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// The reason continuous solvers exist: the paper's sampling at the set's own step straddles
// the narrow feasible interval [0.04, 0.06] (conservatively narrower still) and misses it.
TEST(DiscreteSearch, MissesTheNarrowIntervalAtTheSetsStepAndFindsItFiner) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  const PlacementProblem problem = reference->Problem();
  EXPECT_FALSE(MakePlacementSolver("discrete")->Solve(problem).feasible());
  SolverOptions fine;
  fine.discrete_steps = {0.0025};
  const SolverResult found = MakePlacementSolver("discrete", fine)->Solve(problem);
  ASSERT_TRUE(found.feasible());
  EXPECT_GE(reference->ExactClearance(found.theta), reference->d_safe);
}

}  // namespace
}  // namespace placegrasp
