#include "core/placement/placement_problem.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/procedural_meshes.h"
#include "core/sdf/environment.h"
#include "test_utilities/gradient_checker.h"
#include "test_utilities/reference_problems.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

using test::Translation;

// Smooth exact fields (spheres and a cylinder's side) so central differences are accurate.
Environment SmoothEnvironment() {
  EnvironmentPart ball, post;
  ball.name = "ball", ball.shape = EnvironmentPart::Shape::kSphere, ball.radius = 0.04;
  ball.X_WP = Translation(0.09, 0.03, 0.05);
  post.name = "post", post.shape = EnvironmentPart::Shape::kCylinder, post.radius = 0.02;
  post.length = 1.0;
  post.X_WP = Translation(-0.07, -0.05, 0.0);
  return Environment({ball, post});
}

PlacingFactor Linear(const Eigen::Vector3d& axis, double lower, double upper) {
  PlacingFactor f;
  f.kind = PlacingFactor::Kind::kLinear, f.axis = axis.normalized();
  f.lower = lower, f.upper = upper, f.step = 0.01;
  return f;
}

PlacingFactor Rotation(const Eigen::Vector3d& axis, const Eigen::Vector3d& point, double lower,
                       double upper) {
  PlacingFactor f;
  f.kind = PlacingFactor::Kind::kRotation, f.axis = axis.normalized(), f.point = point;
  f.lower = lower, f.upper = upper, f.step = 0.1;
  return f;
}

struct Fixture {
  Environment environment = SmoothEnvironment();
  GripperModel model{GripperGeometry{}, 0.01};
  ClearanceChecker checker{environment.field(), environment.representative_points(), model,
                           ClearanceMode::kConservative, 0.005};
  PreparedGripper gripper = checker.Prepare(0.03);
  Eigen::Isometry3d X_WO0 = Translation(0.01, -0.02, 0.03);
  Eigen::Isometry3d X_WG0 = [] {
    Eigen::Isometry3d g = Translation(0.02, 0.0, 0.06);
    g.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 0.3, -0.2).normalized()).matrix();
    return g;
  }();
};

std::vector<std::vector<PlacingFactor>> FactorLists() {
  const auto slide = Linear({1, 0.2, 0}, -0.05, 0.06);
  const auto turn = Rotation({0.1, 0, 1}, {0.02, 0.01, 0}, -0.8, 0.9);
  const auto lift = Linear({0, 0, 1}, 0.0, 0.04);
  return {{slide}, {turn}, {slide, turn}, {turn, slide, lift}};
}

// The constraint Jacobian at x against central differences of the constraint values.
::testing::AssertionResult ConstraintJacobianMatches(const PlacementProblem& problem,
                                                     const Eigen::VectorXd& x,
                                                     double tolerance = test::kGradientTolerance) {
  Eigen::VectorXd values;
  Eigen::MatrixXd jacobian;
  problem.Constraints(x, &values, &jacobian);
  const Eigen::MatrixXd numerical = test::NumericalJacobian(
      [&](const Eigen::VectorXd& y) {
        Eigen::VectorXd c;
        problem.Constraints(y, &c);
        return c;
      },
      x);
  return test::DerivativesMatch(jacobian, numerical, tolerance);
}

Eigen::VectorXd ThetaAt(const PlacingSet& set, double fraction) {
  return set.LowerBounds() + fraction * (set.UpperBounds() - set.LowerBounds());
}

TEST(PlacementProblem, ConstraintJacobianMatchesFiniteDifferencesForEveryObjective) {
  Fixture f;
  const ObjectClearanceChecker object(f.environment.field(), f.environment.representative_points(),
                                      SphereMesh(0.01, 8), {true, 0.001, 0.02, {}},
                                      ClearanceMode::kConservative, {0, 0, -0.01});
  MotionSettings settings;
  settings.place_leg = 0.009, settings.retreat = 0.01;
  const MotionChecker motions(f.checker, settings);
  const PreparedGripper released = motions.Released(f.gripper.width);
  for (const auto& factors : FactorLists()) {
    const PlacingSet set = PlacingSet::Parametrised(Translation(0, 0, 0.01), factors);
    for (auto objective : {PlacementObjective::kFeasibility, PlacementObjective::kMaxMargin,
                           PlacementObjective::kClosestToPreferred}) {
      PlacementProblemOptions options;
      options.objective = objective;
      options.object = &object;
      options.prune_beyond = std::numeric_limits<double>::infinity();
      // Every kind of point: gripper, object, and both moved along the leg and the retreat.
      const PlacementProblem problem(set, f.X_WO0, f.X_WG0, f.checker, f.gripper,
                                     f.environment.field(), options,
                                     {&motions, &released, {0.0045, 0.009}, {0.005, 0.01}});
      const int gripper = static_cast<int>(f.gripper.tree.samples().size());
      const int open = static_cast<int>(released.tree.samples().size());
      const int samples = static_cast<int>(object.samples_O().size());
      ASSERT_EQ(problem.num_constraints(), gripper + samples + 2 * (gripper + samples) + 2 * open)
          << "two leg offsets and two retreat offsets give two copies each";
      // Range ends included: the Jacobian holds at the bounds too.
      for (double fraction : {0.0, 0.37, 1.0}) {
        Eigen::VectorXd x = problem.InitialPoint(ThetaAt(set, fraction));
        if (problem.epigraph()) x[problem.num_parameters()] = -0.01;
        EXPECT_TRUE(ConstraintJacobianMatches(problem, x))
            << factors.size() << " factors, " << ToString(objective) << ", at " << fraction;
        Eigen::VectorXd gradient;
        problem.Objective(x, &gradient);
        const Eigen::MatrixXd numerical_objective = test::NumericalJacobian(
            [&](const Eigen::VectorXd& y) {
              return Eigen::VectorXd::Constant(1, problem.Objective(y));
            },
            x);
        EXPECT_TRUE(test::DerivativesMatch(gradient.transpose(), numerical_objective));
      }
    }
  }
}

TEST(PlacementProblem, ConstraintJacobianOverTheCubicGridMatchesFiniteDifferences) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, /*with_rotation=*/true);
  const PlacementProblem problem = reference->Problem();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int s = 0; s < 5; ++s) {
    const Eigen::VectorXd x = problem.InitialPoint(ThetaAt(problem.placing_set(), u(rng)));
    // Cubic-grid derivatives carry O(step · jump of the second derivative) finite-difference
    // error (cubic_grid_sdf_test); a wrong Jacobian term is off by O(1).
    EXPECT_TRUE(ConstraintJacobianMatches(problem, x, 1e-3));
  }
}

// The soft minimum stays within kSoftMinimumError below the smallest constraint and never above
// it, and its gradient is the derivative of its value.
TEST(PlacementProblem, SoftMinimumBoundsTheSmallestConstraintWithItsGradient) {
  Fixture f;
  for (const auto& factors : FactorLists()) {
    const PlacingSet set = PlacingSet::Parametrised(Translation(0, 0, 0.01), factors);
    for (auto objective : {PlacementObjective::kFeasibility, PlacementObjective::kMaxMargin}) {
      PlacementProblemOptions options;
      options.objective = objective;
      const PlacementProblem problem(set, f.X_WO0, f.X_WG0, f.checker, f.gripper,
                                     f.environment.field(), options);
      ASSERT_GT(problem.num_constraints(), 100);
      for (double fraction : {0.0, 0.37, 1.0}) {
        Eigen::VectorXd x = problem.InitialPoint(ThetaAt(set, fraction));
        if (problem.epigraph()) x[problem.num_parameters()] = -0.01;
        Eigen::VectorXd values, gradient;
        problem.Constraints(x, &values);
        double smallest = 0;
        const double s = problem.SoftMinimum(x, &gradient, &smallest);
        EXPECT_EQ(smallest, values.minCoeff());
        EXPECT_LE(s, smallest);
        EXPECT_GE(s, smallest - kSoftMinimumError - 1e-12);
        const Eigen::MatrixXd numerical = test::NumericalJacobian(
            [&](const Eigen::VectorXd& y) {
              return Eigen::VectorXd::Constant(1, problem.SoftMinimum(y));
            },
            x);
        EXPECT_TRUE(test::DerivativesMatch(gradient.transpose(), numerical, 1e-5))
            << factors.size() << " factors, " << ToString(objective) << ", at " << fraction;
      }
    }
  }
}

TEST(PlacementProblem, ConstraintsAreTheCheckersSampleBound) {
  Fixture f;
  const PlacingSet set = PlacingSet::Parametrised(Translation(0, 0, 0.01), FactorLists()[2]);
  PlacementProblemOptions options;
  options.objective = PlacementObjective::kFeasibility;
  const PlacementProblem problem(set, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field(),
                                 options);
  for (double fraction : {0.1, 0.5, 0.9}) {
    const Eigen::VectorXd theta = ThetaAt(set, fraction);
    const Eigen::Isometry3d X_WGf = set.Pose(theta) * f.X_WO0.inverse() * f.X_WG0;
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& p_G : f.gripper.tree.samples()) {
      lowest = std::min(lowest, f.environment.field()->Distance(X_WGf * p_G));
    }
    // Exact field: c_j = f(q_j) − d_safe − r_c − buffer, so min c = B − d_safe − buffer with
    // B of clearance.h's bound C.
    EXPECT_NEAR(problem.SmallestConstraint(theta),
                lowest - 0.005 - f.model.CoveringRadius() - options.buffer, 1e-12);
    EXPECT_TRUE(problem.GripperPose(theta).isApprox(X_WGf, 1e-12));
    EXPECT_DOUBLE_EQ(problem.VerifiedClearance(theta), f.checker.Clearance(f.gripper, X_WGf));
    EXPECT_EQ(problem.VerifiedFeasible(theta), f.checker.IsClear(f.gripper, X_WGf));
  }
}

// Pruned points can never bind: wherever the smallest constraint over every point is within
// the pruning distance, the pruned problem's smallest constraint is the same.
TEST(PlacementProblem, PruningDropsOnlyConstraintsThatCannotBind) {
  Fixture f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (const auto& factors : FactorLists()) {
    const PlacingSet set = PlacingSet::Parametrised(Translation(0, 0, 0.01), factors);
    PlacementProblemOptions all, pruned;
    all.objective = pruned.objective = PlacementObjective::kFeasibility;
    all.prune_beyond = std::numeric_limits<double>::infinity();
    pruned.prune_beyond = 0.005;
    const PlacementProblem full(set, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field(),
                                all);
    const PlacementProblem lean(set, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field(),
                                pruned);
    EXPECT_LE(lean.num_constraints(), full.num_constraints());
    // A single slide or turn leaves part of this gripper far from the environment; with a
    // turn of 1.7 rad on top, every point may come close.
    if (factors.size() == 1) {
      EXPECT_LT(lean.num_constraints(), full.num_constraints());
    }
    EXPECT_EQ(lean.num_points(), full.num_constraints());
    for (int s = 0; s < 200; ++s) {
      Eigen::VectorXd theta(set.dimension());
      for (int i = 0; i < theta.size(); ++i) theta[i] = u(rng);
      theta = set.LowerBounds() + theta.cwiseProduct(set.UpperBounds() - set.LowerBounds());
      const double smallest = full.SmallestConstraint(theta);
      if (smallest <= pruned.prune_beyond) {
        EXPECT_DOUBLE_EQ(lean.SmallestConstraint(theta), smallest);
      } else {
        EXPECT_GT(lean.SmallestConstraint(theta), pruned.prune_beyond);
      }
    }
  }
}

TEST(PlacementProblem, EpigraphStartsFeasibleAndCountsEvaluations) {
  Fixture f;
  const PlacingSet set = PlacingSet::Parametrised(Translation(0, 0, 0.01), FactorLists()[1]);
  PlacementProblemOptions options;
  options.margin_cap = std::numeric_limits<double>::infinity();
  const PlacementProblem problem(set, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field(),
                                 options);
  ASSERT_TRUE(problem.epigraph());
  EXPECT_EQ(problem.num_variables(), 2);
  const Eigen::VectorXd x = problem.InitialPoint(ThetaAt(set, 0.3));
  EXPECT_DOUBLE_EQ(x[1], problem.SmallestConstraint(ThetaAt(set, 0.3)));
  Eigen::VectorXd values;
  problem.Constraints(x, &values);
  EXPECT_NEAR(values.minCoeff(), 0.0, 1e-15);
  EXPECT_EQ(problem.sdf_evaluations(), 3L * problem.num_constraints());
  EXPECT_LT(problem.VariableLowerBounds()[1], -1e19);
}

TEST(PlacementProblem, RejectsPoseListsAndBadOptions) {
  Fixture f;
  const PlacingSet poses = PlacingSet::Discrete({Eigen::Isometry3d::Identity()});
  try {
    PlacementProblem(poses, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use --method discrete"), std::string::npos);
  }
  const PlacingSet set = PlacingSet::Parametrised(Translation(0, 0, 0), FactorLists()[0]);
  PlacementProblemOptions options;
  options.margin_cap = 0;
  EXPECT_THROW(
      PlacementProblem(set, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field(), options),
      std::invalid_argument);
  options = {};
  options.preferred = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(
      PlacementProblem(set, f.X_WO0, f.X_WG0, f.checker, f.gripper, f.environment.field(), options),
      std::invalid_argument);
  EXPECT_THROW(PlacementObjectiveFromString("fastest"), std::invalid_argument);
  EXPECT_EQ(PlacementObjectiveFromString("max-margin"), PlacementObjective::kMaxMargin);
}

}  // namespace
}  // namespace placegrasp
