#include "core/placement/placing_set.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "core/geometry/pose.h"
#include "test_utilities/gradient_checker.h"

namespace placegrasp {
namespace {

PlacingFactor Linear(const Eigen::Vector3d& axis, double lo, double hi, double step) {
  PlacingFactor f;
  f.kind = PlacingFactor::Kind::kLinear;
  f.axis = axis.normalized(), f.lower = lo, f.upper = hi, f.step = step;
  return f;
}

PlacingFactor Rotation(const Eigen::Vector3d& axis, const Eigen::Vector3d& point, double lo,
                       double hi, double step) {
  PlacingFactor f = Linear(axis, lo, hi, step);
  f.kind = PlacingFactor::Kind::kRotation;
  f.point = point;
  return f;
}

Eigen::Isometry3d Nominal() {
  Eigen::Isometry3d n = Eigen::Isometry3d::Identity();
  n.linear() = RotationFromRpy({0.4, -0.2, 1.0});
  n.translation() = Eigen::Vector3d(0.3, -0.1, 0.25);
  return n;
}

TEST(PlacingFactor, SamplesIncludeBothEndsWithinTheStep) {
  const PlacingFactor f = Linear(Eigen::Vector3d::UnitX(), -0.03, 0.03, 0.025);
  const auto s = f.Samples(f.step);
  ASSERT_EQ(s.size(), 4u);  // 3 intervals of 0.02 ≤ 0.025
  EXPECT_DOUBLE_EQ(s.front(), -0.03);
  EXPECT_DOUBLE_EQ(s.back(), 0.03);
  EXPECT_EQ(f.Samples(0.01).size(), 7u);  // exact division: no extra sample
}

TEST(PlacingSet, PoseComposesFactorsInOrder) {
  const PlacingFactor slide = Linear({0, 0, 1}, 0, 0.1, 0.01);
  const PlacingFactor turn = Rotation({0, 0, 1}, {1, 0, 0}, -1, 1, 0.1);
  const PlacingSet set = PlacingSet::Parametrised(Nominal(), {slide, turn});
  const Eigen::Vector2d theta(0.05, 0.3);
  const Eigen::Isometry3d expected = turn.Motion(0.3) * slide.Motion(0.05) * Nominal();
  EXPECT_TRUE(set.Pose(theta).isApprox(expected, 1e-15));
  EXPECT_EQ(set.SampleCount(), 11u * 21u);
  const auto samples = set.Sample();
  ASSERT_EQ(samples.size(), 11u * 21u);
  EXPECT_DOUBLE_EQ(samples[1].theta[0], 0.01);  // first factor varies fastest
  EXPECT_DOUBLE_EQ(samples[11].theta[1], -0.9);
  EXPECT_EQ(set.Sample({0.05, 0.5}).size(), 3u * 5u);
  EXPECT_THROW(set.Sample({0.05}), std::invalid_argument);
  EXPECT_THROW(set.Sample({0.05, 0.0}), std::invalid_argument);
}

// The twist Jacobian predicts how points of the placed object move: dq/dθ_i = ω_i × q + v_i.
// Checked for products of 1, 2 and 3 factors, inside the ranges and at their ends.
TEST(PlacingSet, JacobianMatchesFiniteDifferences) {
  const std::vector<std::vector<PlacingFactor>> sets = {
      {Rotation({0, 1, 1}, {0.2, 0.1, 0}, -0.5, 0.5, 0.1)},
      {Linear({1, 0, 0.3}, -0.05, 0.05, 0.01), Rotation({0, 0, 1}, {0.3, 0, 0}, -1, 1, 0.1)},
      {Rotation({1, 0, 0}, {0, 0.2, 0.2}, -0.3, 0.3, 0.1), Linear({0, 1, 0}, 0, 0.1, 0.01),
       Rotation({0.2, -0.4, 1}, {0.1, -0.1, 0.3}, 0, M_PI, 0.1)},
  };
  const Eigen::Vector3d q_O(0.02, -0.03, 0.05);
  std::mt19937 rng(14);
  for (const auto& factors : sets) {
    const PlacingSet set = PlacingSet::Parametrised(Nominal(), factors);
    std::vector<Eigen::VectorXd> thetas = {set.LowerBounds(), set.UpperBounds()};
    std::uniform_real_distribution<double> u(0, 1);
    for (int s = 0; s < 5; ++s) {
      Eigen::VectorXd t(set.dimension());
      for (int i = 0; i < t.size(); ++i) {
        t[i] = factors[i].lower + u(rng) * (factors[i].upper - factors[i].lower);
      }
      thetas.push_back(t);
    }
    for (const Eigen::VectorXd& theta : thetas) {
      const auto J = set.Jacobian(theta);
      const Eigen::Vector3d q = set.Pose(theta) * q_O;
      Eigen::MatrixXd analytic(3, set.dimension());
      for (int i = 0; i < set.dimension(); ++i) {
        analytic.col(i) = J.col(i).head<3>().cross(q) + J.col(i).tail<3>();
      }
      const Eigen::MatrixXd numerical = test::NumericalJacobian(
          [&](const Eigen::VectorXd& t) { return Eigen::VectorXd(set.Pose(t) * q_O); }, theta);
      EXPECT_TRUE(test::DerivativesMatch(analytic, numerical))
          << set.dimension() << " factors at θ = " << theta.transpose();
    }
  }
}

TEST(ThetaGrid, WalksTheSamplesInTheirOrderAndRefusesAnEmptyFactor) {
  const PlacingSet set = PlacingSet::Parametrised(
      Nominal(), {Linear(Eigen::Vector3d::UnitZ(), 0, 0.04, 0.01),
                  Rotation(Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), -0.3, 0.3, 0.2)});
  const std::vector<double> steps = {0.02, 0.3};
  const std::vector<Placement> placements = set.Sample(steps);
  ThetaGrid grid = set.Grid(steps);
  ASSERT_EQ(grid.size(), placements.size());
  size_t n = 0;
  for (Eigen::VectorXd theta; grid.Next(&theta); ++n) {
    ASSERT_LT(n, placements.size());
    EXPECT_EQ(theta, placements[n].theta) << "θ " << n;
  }
  EXPECT_EQ(n, placements.size());
  Eigen::VectorXd theta;
  EXPECT_FALSE(grid.Next(&theta)) << "a finished grid stays finished";
  EXPECT_THROW(ThetaGrid({{0.1, 0.2}, {}}), std::invalid_argument);
}

// Two factors of 2,001 samples each give 4,004,001 placements: Grid, Sample and SampleCount
// refuse them alike, naming the steps to enlarge.
TEST(PlacingSet, RefusesMorePlacementsThanTheCap) {
  const PlacingSet set = PlacingSet::Parametrised(
      Nominal(), {Linear(Eigen::Vector3d::UnitZ(), 0, 0.2, 0.01),
                  Rotation(Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), -1, 1, 0.1)});
  const std::vector<double> steps = {1e-4, 1e-3};
  for (const auto& attempt : std::vector<std::function<void()>>{
           [&] { set.Grid(steps); }, [&] { set.Sample(steps); }, [&] { set.SampleCount(steps); }}) {
    try {
      attempt();
      ADD_FAILURE() << "4,004,001 placements were not refused";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("has 4004001 placements, more than the cap of 1000000"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(set.SampleCount({0.1, 1.0}), 9u);
}

TEST(PlacingSet, DiscreteSetsSampleAsTheyAre) {
  Eigen::Isometry3d a = Nominal(), b = Nominal();
  b.translation().x() += 0.1;
  const PlacingSet set = PlacingSet::Discrete({a, b});
  EXPECT_FALSE(set.parametrised());
  const auto samples = set.Sample();
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_TRUE(samples[1].X_WOf.isApprox(b));
  EXPECT_EQ(samples[1].theta.size(), 0);
}

TEST(PlacingSet, RejectsInvalidFactorsAndPoses) {
  EXPECT_THROW(PlacingSet::Parametrised(Nominal(), {Linear({1, 0, 0}, 0.1, 0.0, 0.01)}),
               std::invalid_argument);  // reversed
  EXPECT_THROW(PlacingSet::Parametrised(Nominal(), {Linear({1, 0, 0}, 0.1, 0.1, 0.01)}),
               std::invalid_argument);  // empty
  EXPECT_THROW(PlacingSet::Parametrised(Nominal(), {Linear({1, 0, 0}, 0.0, 0.1, 0.0)}),
               std::invalid_argument);  // zero step
  PlacingFactor long_axis = Linear({1, 0, 0}, 0, 0.1, 0.01);
  long_axis.axis = Eigen::Vector3d(2, 0, 0);
  EXPECT_THROW(PlacingSet::Parametrised(Nominal(), {long_axis}), std::invalid_argument);
  EXPECT_THROW(PlacingSet::Parametrised(Nominal(), {}), std::invalid_argument);
  EXPECT_THROW(PlacingSet::Discrete({}), std::invalid_argument);
  Eigen::Isometry3d skewed = Nominal();
  skewed.linear()(0, 1) += 0.01;
  EXPECT_THROW(PlacingSet::Discrete({skewed}), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
