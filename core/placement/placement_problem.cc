#include "core/placement/placement_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/util/invalid_field.h"

namespace placegrasp {

namespace {
constexpr double kMinusInfinity = -1e20;  // what Ipopt and NLopt read as −∞
}

namespace {

void RequireNonNegative(double value, const std::string& field, bool infinity_allowed) {
  if (!(value >= 0) || (!infinity_allowed && !std::isfinite(value))) {
    throw InvalidField(field, std::string("must be a non-negative length in metres") +
                                  (infinity_allowed ? " (or infinity)" : "") + ", got " +
                                  FormatNumber(value));
  }
}

}  // namespace

void PlacementProblemOptions::Validate() const {
  if (!(margin_cap > 0)) {
    throw InvalidField("margin_cap", "must be a positive length in metres (or infinity), got " +
                                         FormatNumber(margin_cap));
  }
  RequireNonNegative(prune_beyond, "prune_beyond", true);
  RequireNonNegative(buffer, "buffer", false);
  RequireNonNegative(object_margin, "object_margin", false);
  for (const Eigen::Vector3d& p : object_samples_O) {
    if (!p.allFinite()) throw InvalidField("object_samples", "has a point that is not finite");
  }
}

void PlacementProblemOptions::Validate(int dimension) const {
  Validate();
  if (preferred.size() != 0 && preferred.size() != dimension) {
    throw InvalidField("preferred", "has " + std::to_string(preferred.size()) +
                                        " values but the placing set has " +
                                        std::to_string(dimension) + " parameters");
  }
  if (!preferred.allFinite()) throw InvalidField("preferred", "must be finite");
}

PlacementProblem::PlacementProblem(const PlacingSet& set, const Eigen::Isometry3d& X_WO0,
                                   const Eigen::Isometry3d& X_WG0, const ClearanceChecker& checker,
                                   const PreparedGripper& gripper,
                                   std::shared_ptr<const SignedDistanceField> field,
                                   PlacementProblemOptions options)
    : set_(set),
      held_(X_WO0, X_WG0),
      checker_(checker),
      gripper_(gripper),
      field_(std::move(field)),
      options_(std::move(options)) {
  if (!set_.parametrised()) {
    throw std::invalid_argument(
        "continuous placement solvers need a parametrised placing set (factors with ranges); "
        "this one is a list of poses: use --method discrete");
  }
  options_.Validate(set_.dimension());
  if (!field_) throw std::invalid_argument("a placement problem needs a signed distance field");
  if (options_.preferred.size() == 0) options_.preferred = CentreTheta();
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p_G : checker_.gripper().SurfaceSamples(gripper_.width)) {
    points.push_back(held_.X_OG() * p_G);
  }
  const size_t gripper_count = points.size();
  points.insert(points.end(), options_.object_samples_O.begin(), options_.object_samples_O.end());
  total_points_ = static_cast<int>(points.size());
  // Pruning (class comment): keep a point unless it clears by more than `keep` everywhere.
  const double keep = options_.prune_beyond + (epigraph() ? options_.margin_cap : 0.0);
  const std::vector<double> motion =
      std::isfinite(keep) ? MotionBounds(points) : std::vector<double>();
  const Eigen::Isometry3d X_WOc = set_.Pose(CentreTheta());
  for (size_t j = 0; j < points.size(); ++j) {
    const bool object_point = j >= gripper_count;
    if (std::isfinite(keep)) {
      const Eigen::Vector3d q = X_WOc * points[j];
      if (field_->Distance(q) - Threshold(object_point, q) - motion[j] > keep) continue;
    }
    points_O_.push_back(points[j]);
    gripper_points_ += !object_point;
  }
  evaluations_ = 0;  // pruning is set-up, not search
}

std::vector<double> PlacementProblem::MotionBounds(
    const std::vector<Eigen::Vector3d>& points_O) const {
  const Eigen::VectorXd centre = CentreTheta();
  const Eigen::VectorXd half = 0.5 * (set_.UpperBounds() - set_.LowerBounds());
  std::vector<double> bounds;
  for (const Eigen::Vector3d& p_O : points_O) {
    Eigen::Vector3d y = set_.nominal() * p_O;  // y_0 = N p_O, at the centre from here on
    double D = 0;
    for (int l = 0; l < set_.dimension(); ++l) {
      const PlacingFactor& f = set_.factors()[l];
      double speed = 1;
      if (f.kind == PlacingFactor::Kind::kRotation) {
        const Eigen::Vector3d r = y - f.point;
        speed = (r - r.dot(f.axis) * f.axis).norm() + D;
      }
      D += half[l] * speed;
      y = f.Motion(centre[l]) * y;
    }
    bounds.push_back(D);
  }
  return bounds;
}

Eigen::VectorXd PlacementProblem::CentreTheta() const {
  return 0.5 * (set_.LowerBounds() + set_.UpperBounds());
}

Eigen::VectorXd PlacementProblem::VariableLowerBounds() const {
  Eigen::VectorXd lower(num_variables());
  lower.head(num_parameters()) = set_.LowerBounds();
  if (epigraph()) lower[num_parameters()] = kMinusInfinity;
  return lower;
}

Eigen::VectorXd PlacementProblem::VariableUpperBounds() const {
  Eigen::VectorXd upper(num_variables());
  upper.head(num_parameters()) = set_.UpperBounds();
  if (epigraph()) upper[num_parameters()] = std::min(options_.margin_cap, 1e20);
  return upper;
}

Eigen::VectorXd PlacementProblem::InitialPoint(const Eigen::VectorXd& theta) const {
  Eigen::VectorXd x(num_variables());
  x.head(num_parameters()) = theta;
  if (epigraph()) x[num_parameters()] = std::min(SmallestConstraint(theta), options_.margin_cap);
  return x;
}

double PlacementProblem::Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  if (gradient) gradient->setZero(num_variables());
  switch (options_.objective) {
    case PlacementObjective::kFeasibility:
      return 0;
    case PlacementObjective::kMaxMargin:
      if (gradient) (*gradient)[num_parameters()] = -1;
      return -x[num_parameters()];
    case PlacementObjective::kClosestToPreferred: {
      const Eigen::VectorXd range = set_.UpperBounds() - set_.LowerBounds();
      const Eigen::VectorXd r = (Theta(x) - options_.preferred).cwiseQuotient(range);
      if (gradient) gradient->head(num_parameters()) = r.cwiseQuotient(range);
      return 0.5 * r.squaredNorm();
    }
  }
  return 0;
}

double PlacementProblem::Threshold(bool object_point, const Eigen::Vector3d& q_W) const {
  if (object_point) return options_.object_margin + options_.buffer;
  double threshold = checker_.d_safe() + checker_.covering_radius() + options_.buffer;
  if (checker_.mode() == ClearanceMode::kConservative)
    threshold += checker_.field().ErrorBound(q_W);
  return threshold;
}

void PlacementProblem::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values,
                                   Eigen::MatrixXd* jacobian) const {
  const int n = num_parameters(), m = num_constraints();
  const Eigen::VectorXd theta = Theta(x);
  const Eigen::Isometry3d X_WOf = set_.Pose(theta);
  Eigen::Matrix<double, 6, Eigen::Dynamic> twists;
  if (jacobian) {
    twists = set_.Jacobian(theta);
    jacobian->resize(m, num_variables());
  }
  values->resize(m);
  const double t = epigraph() ? x[n] : 0.0;
  Eigen::Vector3d g;
  for (int j = 0; j < m; ++j) {
    const Eigen::Vector3d q = X_WOf * points_O_[j];
    const double f = jacobian ? field_->DistanceAndGradient(q, &g) : field_->Distance(q);
    (*values)[j] = f - Threshold(j >= gripper_points_, q) - t;
    if (!jacobian) continue;
    const Eigen::Vector3d q_cross_g = q.cross(g);
    for (int i = 0; i < n; ++i) {
      (*jacobian)(j, i) = q_cross_g.dot(twists.col(i).head<3>()) + g.dot(twists.col(i).tail<3>());
    }
    if (epigraph()) (*jacobian)(j, n) = -1;
  }
  evaluations_ += m;
}

double PlacementProblem::SmallestConstraint(const Eigen::VectorXd& theta) const {
  const Eigen::Isometry3d X_WOf = set_.Pose(theta);
  double smallest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < num_constraints(); ++j) {
    const Eigen::Vector3d q = X_WOf * points_O_[j];
    smallest = std::min(smallest, field_->Distance(q) - Threshold(j >= gripper_points_, q));
  }
  evaluations_ += num_constraints();
  return smallest;
}

double PlacementProblem::VerifiedClearance(const Eigen::VectorXd& theta) const {
  return checker_.Clearance(gripper_, GripperPose(theta), &evaluations_);
}

double PlacementProblem::VerifiedObjectMargin(const Eigen::VectorXd& theta) const {
  const Eigen::Isometry3d X_WOf = set_.Pose(theta);
  const SignedDistanceField& field = checker_.field();
  double margin = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p_O : options_.object_samples_O) {
    const Eigen::Vector3d q = X_WOf * p_O;
    const double bound =
        checker_.mode() == ClearanceMode::kConservative ? field.ErrorBound(q) : 0.0;
    margin = std::min(margin, field.Distance(q) - bound - options_.object_margin);
  }
  evaluations_ += static_cast<long>(options_.object_samples_O.size());
  return margin;
}

bool PlacementProblem::VerifiedFeasible(const Eigen::VectorXd& theta) const {
  if (theta.size() != num_parameters() || !theta.allFinite()) return false;
  if ((theta.array() < set_.LowerBounds().array()).any() ||
      (theta.array() > set_.UpperBounds().array()).any()) {
    return false;
  }
  return checker_.IsClear(gripper_, GripperPose(theta), &evaluations_) &&
         VerifiedObjectMargin(theta) >= 0;
}

}  // namespace placegrasp
