#include "experiments/runners/solver_comparison.h"

#include <gtest/gtest.h>

#include "core/scene/grasp_proposals.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"

namespace placegrasp {
namespace {

// Every method's feasible answers pass the independent re-check, and a continuous method never
// claims more than the verification allows; the reference is at least as good as the coarse
// discrete search.
TEST(SolverComparison, NoMethodClaimsAFalseFeasiblePlacement) {
  const Scene scene = DefaultTask("mug-hanging");
  std::vector<Grasp> grasps = CandidateGrasps(scene);
  grasps.resize(60);
  CompareRequest request;
  request.methods = {"discrete", "nlopt-slsqp", "ceres", "hybrid"};
  const ComparisonResult result = RunComparison(scene, grasps, request);
  ASSERT_EQ(result.summaries.size(), 4u);
  EXPECT_EQ(result.grasps, 60);
  EXPECT_EQ(result.per_grasp.size(), 4u * 60);
  for (const MethodSummary& m : result.summaries) {
    EXPECT_EQ(m.false_feasible, 0) << m.method;
    EXPECT_EQ(m.grasps, 60) << m.method;
    EXPECT_EQ(m.agree_with_reference + m.missed + m.extra, m.grasps) << m.method;
  }
  EXPECT_EQ(result.summaries[0].extra, 0);  // the reference's samples contain the coarse ones
  EXPECT_GE(result.reference.feasible_count, result.summaries[0].feasible);
}

TEST(CompareRequest, AnUnknownMethodIsNamedAsTheMethodsField) {
  CompareRequest request;
  request.methods = {"discrete", "simplex"};
  try {
    request.Validate();
    ADD_FAILURE() << "no error";
  } catch (const InvalidField& e) {
    EXPECT_EQ(e.field(), "methods");
  }
  request.methods = {"discrete"};
  request.reference_refinement = 0.5;
  EXPECT_THROW(request.Validate(), InvalidField);
}

// The methods of a comparison share their settings: one is refused only when none of them
// reads it.
TEST(CompareRequest, RefusesASettingNoneOfItsMethodsReads) {
  CompareRequest request;
  request.methods = {"discrete", "ipopt"};
  request.method_settings.solver.max_seconds = 1;
  EXPECT_NO_THROW(request.Validate());
  request.method_settings.solver.starts = 5;
  try {
    request.Validate();
    ADD_FAILURE() << "no error";
  } catch (const InvalidField& e) {
    EXPECT_EQ(e.field(), "starts");
  }
  request.methods.push_back("hybrid");
  EXPECT_NO_THROW(request.Validate());
}

}  // namespace
}  // namespace placegrasp
