#include "core/sdf/primitive_sdf.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace placegrasp {
namespace {

void RequirePositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

double SignOf(double x) { return x < 0 ? -1.0 : 1.0; }

// Distance of a 2-D point q (already "|p| − half") to a rectangle corner region, as in the
// box SDF; shared by the cylinder (q = (ρ − r, |z| − h)).
double RoundedRectangle(const Eigen::Vector2d& q, Eigen::Vector2d* gradient) {
  const Eigen::Vector2d outside = q.cwiseMax(0.0);
  const double outside_norm = outside.norm();
  if (outside_norm > 0) {
    *gradient = outside / outside_norm;
    return outside_norm;
  }
  const int axis = q.x() >= q.y() ? 0 : 1;
  *gradient = Eigen::Vector2d::Unit(axis);
  return q[axis];
}

}  // namespace

BoxSdf::BoxSdf(const Eigen::Vector3d& size) {
  for (int i = 0; i < 3; ++i) RequirePositive(size[i], "box size");
  half_ = 0.5 * size;
}

double BoxSdf::Distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = p.cwiseAbs() - half_;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double BoxSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const Eigen::Vector3d q = p.cwiseAbs() - half_;
  const Eigen::Vector3d sign(SignOf(p.x()), SignOf(p.y()), SignOf(p.z()));
  const Eigen::Vector3d outside = q.cwiseMax(0.0);
  const double outside_norm = outside.norm();
  if (outside_norm > 0) {
    *gradient = sign.cwiseProduct(outside) / outside_norm;
    return outside_norm;
  }
  int axis = 0;
  const double d = q.maxCoeff(&axis);
  *gradient = sign[axis] * Eigen::Vector3d::Unit(axis);
  return d;
}

SphereSdf::SphereSdf(double radius) : radius_(radius) { RequirePositive(radius, "sphere radius"); }

double SphereSdf::Distance(const Eigen::Vector3d& p) const { return p.norm() - radius_; }

double SphereSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const double n = p.norm();
  *gradient = n > 0 ? Eigen::Vector3d(p / n) : Eigen::Vector3d::UnitZ();
  return n - radius_;
}

Eigen::AlignedBox3d SphereSdf::Bounds() const {
  return {Eigen::Vector3d::Constant(-radius_), Eigen::Vector3d::Constant(radius_)};
}

CylinderSdf::CylinderSdf(double radius, double length)
    : radius_(radius), half_length_(0.5 * length) {
  RequirePositive(radius, "cylinder radius");
  RequirePositive(length, "cylinder length");
}

double CylinderSdf::Distance(const Eigen::Vector3d& p) const {
  Eigen::Vector3d unused;
  return DistanceAndGradient(p, &unused);
}

double CylinderSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector2d radial =
      rho > 0 ? Eigen::Vector2d(p.x() / rho, p.y() / rho) : Eigen::Vector2d::UnitX();
  Eigen::Vector2d g;
  const double d = RoundedRectangle({rho - radius_, std::abs(p.z()) - half_length_}, &g);
  *gradient << g.x() * radial.x(), g.x() * radial.y(), g.y() * SignOf(p.z());
  return d;
}

Eigen::AlignedBox3d CylinderSdf::Bounds() const {
  return {Eigen::Vector3d(-radius_, -radius_, -half_length_),
          Eigen::Vector3d(radius_, radius_, half_length_)};
}

CapsuleSdf::CapsuleSdf(double radius, double length) : radius_(radius), half_length_(0.5 * length) {
  RequirePositive(radius, "capsule radius");
  RequirePositive(length, "capsule length");
}

double CapsuleSdf::Distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d c(0, 0, std::clamp(p.z(), -half_length_, half_length_));
  return (p - c).norm() - radius_;
}

double CapsuleSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const Eigen::Vector3d offset =
      p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -half_length_, half_length_));
  const double n = offset.norm();
  *gradient = n > 0 ? Eigen::Vector3d(offset / n) : Eigen::Vector3d::UnitX();
  return n - radius_;
}

Eigen::AlignedBox3d CapsuleSdf::Bounds() const {
  const double h = half_length_ + radius_;
  return {Eigen::Vector3d(-radius_, -radius_, -h), Eigen::Vector3d(radius_, radius_, h)};
}

}  // namespace placegrasp
