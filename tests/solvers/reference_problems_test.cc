// Every placement method, through the PlacementSearch interface the filter uses, on the shared
// reference problems (test_utilities/reference_problems.h): the feasible answers lie in the
// hand-computed interval, infeasible problems are never reported feasible. Backends that were
// not built are skipped with a message.
#include "test_utilities/reference_problems.h"

#include <gtest/gtest.h>

#include "core/placement/branch_and_bound.h"
#include "core/placement/discrete_search.h"
#include "solvers/continuous_search.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

// The search `method` stands for on one reference problem; the discrete search samples at
// `steps` (finer than the feasible interval, to be a fair entrant).
std::unique_ptr<PlacementSearch> SearchFor(const std::string& method,
                                           const test::ReferenceProblem& reference,
                                           const std::vector<double>& steps,
                                           PlacementProblemOptions options = {}) {
  if (KindOf(method) == MethodKind::kSampling) {
    return std::make_unique<DiscreteSearch>(reference.set.Sample(steps));
  }
  if (KindOf(method) == MethodKind::kCertified) {
    return std::make_unique<BranchAndBoundSearch>(reference.set, reference.grid, steps);
  }
  return std::make_unique<ContinuousSearch>(MakePlacementSolver(method), reference.set,
                                            reference.cubic, std::move(options));
}

SearchOutcome Solve(const PlacementSearch& search, const test::ReferenceProblem& reference) {
  Grasp grasp;
  grasp.X_WG = reference.X_WG0;
  grasp.width = reference.width;
  return search.Search(PickedGrasp{grasp, reference.X_WO0, *reference.checker, *reference.gripper});
}

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, FindsAPlacementInsideTheHandComputedInterval) {
  for (bool rotation : {false, true}) {
    const auto reference = test::MakeSlotProblem("slot", 0.06, rotation);
    ASSERT_TRUE(reference->feasible);
    const auto search =
        SearchFor(GetParam(), *reference,
                  rotation ? std::vector<double>{0.05, 0.0025} : std::vector<double>{0.0025});
    if (!search->available()) GTEST_SKIP() << search->unavailable_reason();
    const SearchOutcome result = Solve(*search, *reference);
    ASSERT_TRUE(result.feasible()) << GetParam() << " (rotation " << rotation
                                   << "): " << ToString(result.status) << ": " << result.message;
    ASSERT_TRUE(result.witness.has_value());
    // Verified by the conservative checker, so the exact clearance (the hand formula) clears.
    EXPECT_GE(reference->ExactClearance(result.witness->theta), reference->d_safe)
        << FormatTheta(result.witness->theta);
    EXPECT_GE(result.witness->place_clearance, reference->d_safe);
    EXPECT_GT(result.sdf_queries, 0);
    EXPECT_GT(result.iterations, 0);
  }
}

TEST_P(EveryMethod, NeverReportsAnInfeasibleProblemFeasible) {
  for (bool rotation : {false, true}) {
    // The gap is narrower than the palm plus 2·d_safe: no placement is clear.
    const auto reference = test::MakeSlotProblem("narrow slot", 0.035, rotation);
    ASSERT_FALSE(reference->feasible);
    const auto search =
        SearchFor(GetParam(), *reference,
                  rotation ? std::vector<double>{0.05, 0.0025} : std::vector<double>{0.0025});
    if (!search->available()) GTEST_SKIP() << search->unavailable_reason();
    const SearchOutcome result = Solve(*search, *reference);
    EXPECT_FALSE(result.feasible()) << GetParam() << ": " << result.message;
    EXPECT_FALSE(result.witness.has_value());
  }
}

TEST_P(EveryMethod, EveryObjectiveEndsInsideTheInterval) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  for (auto objective : {PlacementObjective::kFeasibility, PlacementObjective::kMaxMargin,
                         PlacementObjective::kClosestToPreferred}) {
    PlacementProblemOptions options;
    options.objective = objective;
    const auto search = SearchFor(GetParam(), *reference, {0.0025}, options);
    if (!search->available()) GTEST_SKIP() << search->unavailable_reason();
    const SearchOutcome result = Solve(*search, *reference);
    ASSERT_TRUE(result.feasible()) << ToString(objective) << ": " << result.message;
    EXPECT_GE(reference->ExactClearance(result.witness->theta), reference->d_safe);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, EveryMethod, ::testing::ValuesIn(PlacementMethodNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// The reason continuous solvers exist: the paper's sampling at the set's own step straddles
// the narrow feasible interval [0.04, 0.06] (conservatively narrower still) and misses it.
TEST(DiscreteSearch, MissesTheNarrowIntervalAtTheSetsStepAndFindsItFiner) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  EXPECT_FALSE(Solve(DiscreteSearch(reference->set.Sample()), *reference).feasible());
  const SearchOutcome found = Solve(DiscreteSearch(reference->set.Sample({0.0025})), *reference);
  ASSERT_TRUE(found.feasible());
  EXPECT_GE(reference->ExactClearance(found.witness->theta), reference->d_safe);
}

}  // namespace
}  // namespace placegrasp
