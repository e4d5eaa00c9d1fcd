#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace placegrasp::test {

/// Central-difference Jacobian of f: Rⁿ → Rᵐ with step cbrt(eps)·max(1, |x_i|) per coordinate
/// (balances truncation O(h²) against rounding O(eps/h); DESIGN §8).
inline Eigen::MatrixXd NumericalJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x) {
  const double base_step = std::cbrt(std::numeric_limits<double>::epsilon());
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (int i = 0; i < x.size(); ++i) {
    const double h = base_step * std::max(1.0, std::abs(x[i]));
    Eigen::VectorXd plus = x, minus = x;
    plus[i] += h, minus[i] -= h;
    J.col(i) = (f(plus) - f(minus)) / (2 * h);
  }
  return J;
}

/// Tolerance for comparing analytic and central-difference derivatives: errors are
/// O(eps^(2/3)) ≈ 4e-11 for smooth functions of unit scale, so 1e-6 (≈ sqrt of a 1e-12
/// round-off budget) only fails on a wrong derivative, never on noise.
inline constexpr double kGradientTolerance = 1e-6;

/// Passes when |analytic − numerical| ≤ tolerance·max(1, |numerical|) entry-wise; the message
/// prints both matrices at full precision so the case can be pasted into a test.
inline ::testing::AssertionResult DerivativesMatch(const Eigen::MatrixXd& analytic,
                                                   const Eigen::MatrixXd& numerical,
                                                   double tolerance = kGradientTolerance) {
  if (analytic.rows() != numerical.rows() || analytic.cols() != numerical.cols()) {
    return ::testing::AssertionFailure() << "shape " << analytic.rows() << "x" << analytic.cols()
                                         << " vs " << numerical.rows() << "x" << numerical.cols();
  }
  const double scale = std::max(1.0, numerical.cwiseAbs().maxCoeff());
  const double error = (analytic - numerical).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  std::ostringstream m;
  m.precision(17);
  m << "max error " << error << "\nanalytic:\n" << analytic << "\nnumerical:\n" << numerical;
  return ::testing::AssertionFailure() << m.str();
}

/// Checks a scalar field's analytic gradient at p against central differences.
template <typename Field>
::testing::AssertionResult GradientMatches(const Field& field, const Eigen::Vector3d& p,
                                           double tolerance = kGradientTolerance) {
  Eigen::Vector3d gradient;
  field.DistanceAndGradient(p, &gradient);
  const Eigen::MatrixXd numerical = NumericalJacobian(
      [&](const Eigen::VectorXd& x) {
        return Eigen::VectorXd::Constant(1, field.Distance(Eigen::Vector3d(x)));
      },
      p);
  auto result = DerivativesMatch(gradient.transpose(), numerical, tolerance);
  if (!result) {
    result << "\nat p = [" << p.transpose() << "]";
  }
  return result;
}

}  // namespace placegrasp::test
