#include "core/grasps/grasp_quality.h"

#include <algorithm>
#include <cmath>

namespace placegrasp {

AntipodalQuality::AntipodalQuality(const TriangleMesh& mesh, double friction)
    : centre_(mesh.CentreOfMass()), cos_cone_(std::cos(std::atan(friction))) {
  for (const Eigen::Vector3d& v : mesh.vertices) radius_ = std::max(radius_, (v - centre_).norm());
}

double AntipodalQuality::Alignment(double cos_theta) const {
  return std::clamp((cos_theta - cos_cone_) / (1 - cos_cone_), 0.0, 1.0);
}

double AntipodalQuality::Centring(const Eigen::Vector3d& contact_a,
                                  const Eigen::Vector3d& contact_b) const {
  const Eigen::Vector3d axis = contact_b - contact_a;
  if (!(radius_ > 0) || !(axis.norm() > 0)) return 0;
  const double lever = (centre_ - contact_a).cross(axis.normalized()).norm();
  return 1 - std::min(1.0, lever / radius_);
}

double AntipodalQuality::operator()(double cos_theta, const Eigen::Vector3d& contact_a,
                                    const Eigen::Vector3d& contact_b) const {
  return 0.5 * (Alignment(cos_theta) + Centring(contact_a, contact_b));
}

}  // namespace placegrasp
