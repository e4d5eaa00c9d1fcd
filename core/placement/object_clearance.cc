#include "core/placement/object_clearance.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "core/geometry/pose.h"
#include "core/geometry/surface_samples.h"
#include "core/sdf/mesh_sdf.h"
#include "core/util/invalid_field.h"

namespace placegrasp {

void ObjectClearanceSettings::Validate() const {
  RequireNonNegativeLength(margin, "object_clearance.margin");
  RequirePositive(spacing, "object_clearance.spacing");
}

ObjectClearanceChecker::ObjectClearanceChecker(std::shared_ptr<const SignedDistanceField> field,
                                               std::vector<Eigen::Vector3d> environment_points,
                                               const TriangleMesh& mesh_O,
                                               const ObjectClearanceSettings& settings,
                                               ClearanceMode mode, const Eigen::Vector3d& leg_W,
                                               double resolution)
    : field_(std::move(field)),
      environment_points_(std::move(environment_points)),
      settings_(settings),
      mode_(mode),
      leg_W_(leg_W),
      resolution_(resolution) {
  settings_.Validate();
  RequirePositive(resolution, "object_clearance resolution");
  if (!field_) throw std::invalid_argument("the object clearance check needs a field");
  if (!leg_W_.allFinite()) throw std::invalid_argument("the object's place leg is not finite");
  SurfaceSamples samples = SampleSurface(mesh_O, settings_.spacing);
  sample_covering_radius_ = samples.covering_radius;
  covering_radius_ = mode == ClearanceMode::kConservative ? samples.covering_radius : 0.0;
  tree_ = SampleTree(std::move(samples.points), kClearanceLeafSize);
  solid_O_ = std::make_unique<MeshSdf>(mesh_O, "the object mesh");
}

ObjectClearanceChecker::~ObjectClearanceChecker() = default;

double ObjectClearanceChecker::SampleValue(const Eigen::Vector3d& p_W) const {
  return mode_ == ClearanceMode::kConservative ? field_->LowerBound(p_W) : field_->Distance(p_W);
}

double ObjectClearanceChecker::NodeBound(const SampleTree::Node& node,
                                         const Eigen::Isometry3d& X_WO) const {
  return SampleValue(X_WO * node.centre) - node.radius - covering_radius_;
}

double ObjectClearanceChecker::SampleBound(const Eigen::Vector3d& p_O,
                                           const Eigen::Isometry3d& X_WO) const {
  return SampleValue(X_WO * p_O) - covering_radius_;
}

bool ObjectClearanceChecker::EnvironmentInside(const Eigen::Isometry3d& X_WO) const {
  const Eigen::Isometry3d X_OW = X_WO.inverse();
  for (const Eigen::Vector3d& p_W : environment_points_) {
    if (solid_O_->Distance(X_OW * p_W) < 0) return true;
  }
  return false;
}

SegmentClearance ObjectClearanceChecker::Sweep(const StraightMotion& motion) const {
  SegmentClearance out;
  out.clear = SweptBound<ObjectClearanceChecker>(*this, motion, resolution_, &out).Clear();
  if (out.clear) out.blocked_at = std::numeric_limits<double>::quiet_NaN();
  return out;
}

ObjectClearance ObjectClearanceChecker::Check(const Eigen::Isometry3d& X_WOf) const {
  if (!X_WOf.matrix().allFinite()) {
    throw std::invalid_argument("a placement pose is not finite: " + FormatPose(X_WOf));
  }
  constexpr double kInside = -std::numeric_limits<double>::infinity();
  ObjectClearance out;
  if (EnvironmentInside(X_WOf)) {
    out.at_place = kInside;
    return out;
  }
  const SegmentClearance place = Sweep({X_WOf, Eigen::Vector3d::Zero()});
  out.at_place = place.clearance;
  if (!place.clear || leg_W_.isZero()) {
    out.clear = place.clear;
    return out;
  }
  const StraightMotion leg = StraightMotion::Ending(X_WOf, leg_W_);
  if (EnvironmentInside(leg.start)) {  // part (b) at the leg's start, as CheckSegment does
    out.along_leg = kInside;
    out.leg_blocked_at = 0;
    return out;
  }
  const SegmentClearance along = Sweep(leg);
  out.along_leg = along.clearance;
  out.leg_blocked_at = along.blocked_at;
  out.clear = along.clear;
  return out;
}

long ObjectClearanceChecker::CountBlocked(const std::vector<ObjectClearance>& verdicts) {
  return std::count_if(verdicts.begin(), verdicts.end(),
                       [](const ObjectClearance& o) { return !o.clear; });
}

std::vector<ObjectClearance> ObjectClearanceChecker::CheckAll(
    const std::vector<Placement>& placements) const {
  std::vector<ObjectClearance> out(placements.size());
  tbb::parallel_for(size_t{0}, placements.size(),
                    [&](size_t i) { out[i] = Check(placements[i].X_WOf); });
  return out;
}

}  // namespace placegrasp
