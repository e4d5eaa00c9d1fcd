#include "core/placement/placing_set.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/geometry/pose.h"
#include "core/util/invalid_field.h"

namespace placegrasp {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

std::vector<double> ResolvedSteps(const std::vector<PlacingFactor>& factors,
                                  const std::vector<double>& steps) {
  if (steps.empty()) {
    std::vector<double> own;
    for (const auto& f : factors) own.push_back(f.step);
    return own;
  }
  if (steps.size() != factors.size()) {
    throw std::invalid_argument("the placing set has " + std::to_string(factors.size()) +
                                " factors but " + std::to_string(steps.size()) +
                                " steps were given");
  }
  return steps;
}

}  // namespace

Eigen::Isometry3d PlacingFactor::Motion(double theta) const {
  if (kind == Kind::kLinear) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.translation() = theta * axis;
    return m;
  }
  return RotationAboutLine(axis, point, theta);
}

Eigen::Matrix<double, 6, 1> PlacingFactor::Twist() const {
  Eigen::Matrix<double, 6, 1> xi;
  if (kind == Kind::kLinear) {
    xi << Eigen::Vector3d::Zero(), axis;
  } else {
    xi << axis, point.cross(axis);  // v = −ω × c for a rotation about the line through c
  }
  return xi;
}

std::vector<double> PlacingFactor::Samples(double sample_step) const {
  CheckStep(sample_step, "a placing-set step");
  const double count = std::max(1.0, std::ceil((upper - lower) / sample_step - 1e-9)) + 1;
  if (count > kMaxPlacements) {
    std::ostringstream m;
    m << "a placing-set step of " << sample_step << " over a range of " << upper - lower
      << " gives " << static_cast<long long>(count) << " samples, more than the cap of "
      << static_cast<long long>(kMaxPlacements) << " placements; use a larger step";
    throw std::invalid_argument(m.str());
  }
  const int intervals = static_cast<int>(count) - 1;
  std::vector<double> samples(intervals + 1);
  for (int i = 0; i <= intervals; ++i) samples[i] = lower + (upper - lower) * i / intervals;
  return samples;
}

void PlacingFactor::Validate(const std::string& what) const {
  if (!axis.allFinite() || std::abs(axis.norm() - 1.0) > 1e-9) {
    std::ostringstream m;
    m << what << " axis must be a unit vector, got [" << axis.transpose()
      << "]; normalise it in the file";
    throw std::invalid_argument(m.str());
  }
  if (!point.allFinite()) throw std::invalid_argument(what + " point has a NaN or infinite entry");
  if (!std::isfinite(lower) || !std::isfinite(upper)) {
    throw std::invalid_argument(what + " range has a NaN or infinite bound");
  }
  if (!(lower < upper)) {
    std::ostringstream m;
    m << what << " range [" << lower << ", " << upper << "] is "
      << (lower == upper ? "empty" : "reversed") << "; give [lower, upper] with lower < upper";
    throw std::invalid_argument(m.str());
  }
  CheckStep(step, what + " step");
}

void CheckStep(double step, const std::string& field) { RequirePositive(step, field); }

PlacingSet PlacingSet::Parametrised(const Eigen::Isometry3d& nominal,
                                    std::vector<PlacingFactor> factors) {
  CheckRigidTransform(nominal, "placing_set nominal pose");
  if (factors.empty()) throw std::invalid_argument("a parametrised placing set needs factors");
  for (size_t i = 0; i < factors.size(); ++i) {
    factors[i].Validate("placing_set factor " + std::to_string(i));
  }
  PlacingSet set;
  set.nominal_ = nominal;
  set.factors_ = std::move(factors);
  return set;
}

PlacingSet PlacingSet::Discrete(std::vector<Eigen::Isometry3d> poses) {
  if (poses.empty()) throw std::invalid_argument("placing_set poses list is empty");
  for (size_t i = 0; i < poses.size(); ++i) {
    CheckRigidTransform(poses[i], "placing_set pose " + std::to_string(i));
  }
  PlacingSet set;
  set.poses_ = std::move(poses);
  return set;
}

Eigen::Isometry3d PlacingSet::Pose(const Eigen::VectorXd& theta) const {
  Eigen::Isometry3d X = nominal_;
  for (int i = 0; i < dimension(); ++i) X = factors_[i].Motion(theta[i]) * X;
  return X;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> PlacingSet::Jacobian(const Eigen::VectorXd& theta) const {
  const int n = dimension();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  Eigen::Isometry3d outer = Eigen::Isometry3d::Identity();  // M_k ⋯ M_{i+1}
  for (int i = n - 1; i >= 0; --i) {
    J.col(i) = Adjoint(outer) * factors_[i].Twist();
    outer = outer * factors_[i].Motion(theta[i]);
  }
  return J;
}

size_t PlacingSet::SampleCount(const std::vector<double>& steps) const {
  return parametrised() ? Grid(steps).size() : poses_.size();
}

std::vector<Placement> PlacingSet::Sample(const std::vector<double>& steps) const {
  std::vector<Placement> out;
  if (!parametrised()) {
    for (size_t i = 0; i < poses_.size(); ++i) {
      out.push_back({Eigen::VectorXd(), poses_[i], static_cast<int>(i)});
    }
    return out;
  }
  ThetaGrid grid = Grid(steps);
  out.reserve(grid.size());
  for (Eigen::VectorXd theta; grid.Next(&theta);) {
    out.push_back({theta, Pose(theta), static_cast<int>(out.size())});
  }
  return out;
}

ThetaGrid PlacingSet::Grid(const std::vector<double>& steps) const {
  const std::vector<double> s = ResolvedSteps(factors_, steps);
  std::vector<std::vector<double>> axes;
  double count = 1;
  for (int i = 0; i < dimension(); ++i) {
    axes.push_back(factors_[i].Samples(s[i]));
    count *= static_cast<double>(axes.back().size());
  }
  if (count > kMaxPlacements) {
    std::ostringstream m;
    m << "the placing set sampled at steps [";
    for (size_t i = 0; i < s.size(); ++i) m << (i ? ", " : "") << s[i];
    m << "] has " << static_cast<long long>(count) << " placements, more than the cap of "
      << static_cast<long long>(kMaxPlacements)
      << "; use larger steps (--step-linear, --step-angle or the scene's `step:`)";
    throw std::invalid_argument(m.str());
  }
  return ThetaGrid(std::move(axes));
}

ThetaGrid::ThetaGrid(std::vector<std::vector<double>> axes)
    : axes_(std::move(axes)), counter_(axes_.size(), 0) {
  for (const std::vector<double>& values : axes_) {
    if (values.empty()) throw std::invalid_argument("a θ grid needs values for every factor");
  }
}

bool ThetaGrid::Next(Eigen::VectorXd* theta) {
  if (done_) return false;
  const int n = static_cast<int>(axes_.size());
  theta->resize(n);
  for (int i = 0; i < n; ++i) (*theta)[i] = axes_[i][counter_[i]];
  // The odometer: the first factor fastest; done once every counter wrapped.
  done_ = true;
  for (int i = 0; i < n && done_; ++i) {
    done_ = ++counter_[i] == axes_[i].size();
    if (done_) counter_[i] = 0;
  }
  return true;
}

size_t ThetaGrid::size() const {
  size_t count = 1;
  for (const std::vector<double>& values : axes_) count *= values.size();
  return count;
}

Eigen::VectorXd PlacingSet::LowerBounds() const {
  Eigen::VectorXd b(dimension());
  for (int i = 0; i < dimension(); ++i) b[i] = factors_[i].lower;
  return b;
}

Eigen::VectorXd PlacingSet::UpperBounds() const {
  Eigen::VectorXd b(dimension());
  for (int i = 0; i < dimension(); ++i) b[i] = factors_[i].upper;
  return b;
}

Eigen::Matrix<double, 6, 6> Adjoint(const Eigen::Isometry3d& X) {
  Eigen::Matrix<double, 6, 6> ad = Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Matrix3d R = X.linear();
  ad.topLeftCorner<3, 3>() = R;
  ad.bottomRightCorner<3, 3>() = R;
  ad.bottomLeftCorner<3, 3>() = Skew(X.translation()) * R;
  return ad;
}

}  // namespace placegrasp
