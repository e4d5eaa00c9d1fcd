#include "core/sdf/composite_sdf.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/geometry/pose.h"

namespace placegrasp {

Eigen::AlignedBox3d TransformBox(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& pose) {
  Eigen::AlignedBox3d out;
  if (box.isEmpty()) return out;
  for (int c = 0; c < 8; ++c) {
    out.extend(pose * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return out;
}

PosedSdf::PosedSdf(std::shared_ptr<const SignedDistanceField> field, const Eigen::Isometry3d& X_WS)
    : field_(std::move(field)), X_WS_(X_WS), X_SW_(X_WS.inverse()) {
  CheckRigidTransform(X_WS, "the pose of a signed distance field");
}

double PosedSdf::Distance(const Eigen::Vector3d& p_W) const {
  return field_->Distance(X_SW_ * p_W);
}

double PosedSdf::DistanceAndGradient(const Eigen::Vector3d& p_W, Eigen::Vector3d* gradient) const {
  Eigen::Vector3d g_S;
  const double d = field_->DistanceAndGradient(X_SW_ * p_W, &g_S);
  *gradient = X_WS_.linear() * g_S;
  return d;
}

Eigen::AlignedBox3d PosedSdf::Bounds() const { return TransformBox(field_->Bounds(), X_WS_); }

UnionSdf::UnionSdf(std::vector<std::shared_ptr<const SignedDistanceField>> parts)
    : parts_(std::move(parts)) {
  if (parts_.empty()) throw std::logic_error("UnionSdf needs at least one part");
  for (const auto& part : parts_) {
    bounds_.extend(part->Bounds());
    max_error_bound_ = std::max(max_error_bound_, part->MaxErrorBound());
  }
}

double UnionSdf::ErrorBound(const Eigen::Vector3d& p) const {
  if (max_error_bound_ == 0) return 0.0;
  double e = 0;
  for (const auto& part : parts_) e = std::max(e, part->ErrorBound(p));
  return e;
}

bool UnionSdf::DistanceIsUpperBound() const {
  return std::all_of(parts_.begin(), parts_.end(),
                     [](const auto& part) { return part->DistanceIsUpperBound(); });
}

double UnionSdf::UpperBound(const Eigen::Vector3d& p) const {
  double u = std::numeric_limits<double>::infinity();
  for (const auto& part : parts_) u = std::min(u, part->UpperBound(p));
  return u;
}

double UnionSdf::Distance(const Eigen::Vector3d& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& part : parts_) d = std::min(d, part->Distance(p));
  return d;
}

double UnionSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& part : parts_) {
    Eigen::Vector3d g;
    const double d = part->DistanceAndGradient(p, &g);
    if (d < best) best = d, *gradient = g;
  }
  return best;
}

void UnionSdf::SampleLattice(const GridLattice& lattice, double band, std::vector<float>* values,
                             const ProgressCallback& progress) const {
  // Part i's nodes count after the i parts before it.
  const auto part_progress = [&](size_t i) -> ProgressCallback {
    if (!progress) return {};
    const long parts = static_cast<long>(parts_.size());
    return [&progress, i, parts](long done, long total) {
      progress(static_cast<long>(i) * total + done, parts * total);
    };
  };
  // The minimum of lower bounds is a lower bound of the minimum.
  parts_.front()->SampleLattice(lattice, band, values, part_progress(0));
  std::vector<float> part_values;
  for (size_t i = 1; i < parts_.size(); ++i) {
    parts_[i]->SampleLattice(lattice, band, &part_values, part_progress(i));
    for (size_t n = 0; n < values->size(); ++n) {
      (*values)[n] = std::min((*values)[n], part_values[n]);
    }
  }
}

}  // namespace placegrasp
