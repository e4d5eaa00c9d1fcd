#include <gtest/gtest.h>

#include "core/placement/placement_problem.h"
#include "core/sdf/environment.h"
#include "solvers/continuous_search.h"
#include "solvers/placement_methods.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

using test::BoxPart;
using test::Translation;

constexpr double kDSafe = 0.005, kWidth = 0.04;

// The gripper at the origin (z_G = world +z) holds an object at the origin; the placing set
// slides it along x in [-0.1, 0.1] and the place leg comes 5 cm down into g_f. A bar 2 cm above
// the gripper over x in [-0.16, -0.04] leaves every g_f clear but blocks the legs of the
// placements under it.
// Asked for the placement closest to x = -0.08, a solver without the motions ends under the
// bar; with the blocked leg's poses added as constraints (ConstrainMotions, the exchange
// ContinuousSearch runs) it ends where the leg is clear, and the answer verifies.
TEST(MotionConstraints, TheSolverMovesThePlacementOutFromUnderABarAcrossTheLeg) {
  const GripperModel model(GripperGeometry{}, 0.004);
  double top = -1, left = 1;  // the gripper's top and its extent towards -x
  {
    const Environment none({BoxPart("far", {0.01, 0.01, 0.01}, Translation(9, 9, 9))});
    const ClearanceChecker probe(none.field(), {}, model, ClearanceMode::kConservative, kDSafe);
    const PreparedGripper prepared = probe.Prepare(kWidth);  // alive while read
    for (const Eigen::Vector3d& p : prepared.tree.samples()) {
      top = std::max(top, p.z());
      left = std::min(left, p.x());
    }
  }
  const Environment environment(
      {BoxPart("bar", {0.12, 0.4, 0.004}, Translation(-0.1, 0, top + 0.022))});  // x < -0.04
  const ClearanceChecker checker(environment.field(), environment.representative_points(), model,
                                 ClearanceMode::kConservative, kDSafe);
  const PreparedGripper gripper = checker.Prepare(kWidth);
  MotionSettings settings;
  settings.place_direction = -Eigen::Vector3d::UnitZ();
  const MotionChecker motions(checker, settings);
  const PreparedGripper released = motions.Released(kWidth);

  PlacingFactor slide;
  slide.kind = PlacingFactor::Kind::kLinear, slide.axis = Eigen::Vector3d::UnitX();
  slide.lower = -0.1, slide.upper = 0.1, slide.step = 0.01;
  const PlacingSet set = PlacingSet::Parametrised(Eigen::Isometry3d::Identity(), {slide});
  PlacementProblemOptions options;
  options.objective = PlacementObjective::kClosestToPreferred;
  options.preferred = Eigen::VectorXd::Constant(1, -0.08);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const auto solver = MakePlacementSolver("nlopt-slsqp");
  if (!solver->available()) GTEST_SKIP() << solver->unavailable_reason();

  const PlacementProblem two_pose(set, I, I, checker, gripper, environment.field(), options);
  const SolverResult under = solver->Solve(two_pose);
  ASSERT_TRUE(under.feasible()) << under.message;
  EXPECT_NEAR(under.theta[0], -0.08, 1e-3);
  EXPECT_FALSE(motions.PlaceLeg(gripper, set.Pose(under.theta)).clear);

  // The exchange: constrain the poses around the blocked one, solve again from the answer.
  PlacementMotions motions_in{&motions, &released, {}, {}};
  SolverResult out = under;
  int rounds = 0;
  for (; rounds < kMotionRounds; ++rounds) {
    const PlacementProblem problem(set, I, I, checker, gripper, environment.field(), options,
                                   motions_in);
    out = solver->Solve(problem);
    if (out.feasible()) break;
    ASSERT_EQ(out.status, SearchStatus::kRejectedByVerification) << out.message;
    ASSERT_TRUE(ConstrainMotions(problem, out.theta, &motions_in));
  }
  ASSERT_TRUE(out.feasible()) << out.message;
  EXPECT_GE(rounds, 1) << "the first solve must have been refused for its leg";
  EXPECT_FALSE(motions_in.leg_offsets.empty());
  EXPECT_GT(out.theta[0] + left, -0.04) << "the gripper must leave the bar's shadow";
  EXPECT_TRUE(motions.PlaceLeg(gripper, set.Pose(out.theta)).clear);
  const PlacementProblem checked(set, I, I, checker, gripper, environment.field(), options,
                                 {&motions, &released, {}, {}});
  EXPECT_TRUE(checked.VerifiedFeasible(out.theta));
  // And the check refuses the two-pose answer, naming the leg.
  EXPECT_EQ(checked.VerificationFailure(under.theta), "the place leg is blocked");
}

}  // namespace
}  // namespace placegrasp
