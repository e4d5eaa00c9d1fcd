#include "core/clearance.h"

#include <cmath>
#include <limits>
#include <stdexcept>


namespace placegrasp {

const char* ToString(ClearanceMode mode) {
  return mode == ClearanceMode::kConservative ? "conservative" : "nominal";
}

ClearanceMode ClearanceModeFromString(const std::string& name) {
  if (name == "conservative") return ClearanceMode::kConservative;
  if (name == "nominal") return ClearanceMode::kNominal;
  throw std::invalid_argument("unknown clearance mode '" + name + "'; use conservative or nominal");
}

ClearanceChecker::ClearanceChecker(std::shared_ptr<const SignedDistanceField> field,
                                   std::vector<Eigen::Vector3d> environment_points,
                                   const GripperModel& gripper, ClearanceMode mode, double d_safe)
    : field_(std::move(field)),
      environment_points_(std::move(environment_points)),
      gripper_(gripper),
      mode_(mode),
      d_safe_(d_safe),
      covering_radius_(mode == ClearanceMode::kConservative ? gripper.CoveringRadius() : 0.0) {
  if (!(d_safe >= 0) || !std::isfinite(d_safe)) {
    throw std::invalid_argument("d_safe must be a non-negative length in metres, got " +
                                std::to_string(d_safe));
  }
}

PreparedGripper ClearanceChecker::Prepare(double width) const {
  return {width, gripper_.SurfaceSamples(width), GripperBoxesSdf(gripper_.Boxes(width))};
}

double ClearanceChecker::SampleValue(const Eigen::Vector3d& p_W) const {
  const double value = field_->Distance(p_W);
  return mode_ == ClearanceMode::kConservative ? value - field_->ErrorBound(p_W) : value;
}

double ClearanceChecker::DeepestEnvironmentPoint(const PreparedGripper& gripper,
                                                 const Eigen::Isometry3d& X_WG) const {
  double deepest = std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  for (const Eigen::Vector3d& e_W : environment_points_) {
    const double d = gripper.boxes.Distance(X_GW * e_W);
    if (d < 0) deepest = std::min(deepest, d);
  }
  return deepest;
}

double ClearanceChecker::Clearance(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG,
                                   long* queries) const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p_G : gripper.samples_G) {
    lowest = std::min(lowest, SampleValue(X_WG * p_G));
  }
  const double sphere_bound =
      SampleValue(X_WG * gripper_.BoundingSphereCentre()) - gripper_.BoundingSphereRadius();
  if (queries) *queries += static_cast<long>(gripper.samples_G.size()) + 1;
  // Both are lower bounds of the clearance, so is the larger; IsClear uses the same two.
  return std::min(std::max(lowest - covering_radius_, sphere_bound),
                  DeepestEnvironmentPoint(gripper, X_WG));
}

bool ClearanceChecker::IsClear(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG,
                               long* queries) const {
  const Eigen::Vector3d centre = X_WG * gripper_.BoundingSphereCentre();
  long count = 1;
  const bool sphere_clear = SampleValue(centre) - gripper_.BoundingSphereRadius() >= d_safe_;
  bool clear = true;
  if (!sphere_clear) {
    const double threshold = d_safe_ + covering_radius_;
    for (const Eigen::Vector3d& p_G : gripper.samples_G) {
      ++count;
      if (SampleValue(X_WG * p_G) < threshold) {
        clear = false;
        break;
      }
    }
    if (clear)
      clear = DeepestEnvironmentPoint(gripper, X_WG) == std::numeric_limits<double>::infinity();
  }
  if (queries) *queries += count;
  return clear;
}

}  // namespace placegrasp
