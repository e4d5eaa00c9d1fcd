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

void PlacementProblemOptions::Validate() const {
  if (!(margin_cap > 0)) {
    throw InvalidField("margin_cap", "must be a positive length in metres (or infinity), got " +
                                         FormatNumber(margin_cap));
  }
  RequireNonNegativeLength(prune_beyond, "prune_beyond", true);
  RequireNonNegativeLength(buffer, "buffer");
  if (!(motion_spacing > 0) || !std::isfinite(motion_spacing)) {
    throw InvalidField("motion_spacing",
                       "must be a positive length in metres, got " + FormatNumber(motion_spacing));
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
                                   PlacementProblemOptions options, PlacementMotions motions)
    : set_(set),
      held_(X_WO0, X_WG0),
      checker_(checker),
      gripper_(gripper),
      field_(std::move(field)),
      options_(std::move(options)),
      motions_(motions) {
  if (!set_.parametrised()) {
    throw std::invalid_argument(
        "continuous placement solvers need a parametrised placing set (factors with ranges); "
        "this one is a list of poses: use --method discrete");
  }
  options_.Validate(set_.dimension());
  if (!field_) throw std::invalid_argument("a placement problem needs a signed distance field");
  if (motions_.checker && !motions_.released) {
    throw std::invalid_argument("a placement problem with motions needs the released gripper");
  }
  if (options_.preferred.size() == 0) options_.preferred = CentreTheta();
}

const std::vector<PlacementProblem::Point>& PlacementProblem::Points() const {
  if (points_) return *points_;
  points_.emplace();
  // Pruning (class comment): keep a point unless it clears by more than `keep` everywhere.
  const double keep = options_.prune_beyond + (epigraph() ? options_.margin_cap : 0.0);
  const Eigen::VectorXd centre = CentreTheta();
  const Eigen::VectorXd half = 0.5 * (set_.UpperBounds() - set_.LowerBounds());
  const Eigen::Isometry3d X_WOc = set_.Pose(centre);
  const auto add = [&](const Point& point) {
    ++total_points_;
    if (std::isfinite(keep)) {
      const Eigen::Vector3d q = X_WOc * point.p_O + point.offset_W;
      const double at_centre = FieldOf(point).Distance(q) - Threshold(point, q);
      if (at_centre - MotionBound(point, centre, half) > keep) return;
    }
    points_->push_back(point);
  };
  const auto add_gripper = [&](double width, const Eigen::Vector3d& shift_G,
                               const Eigen::Vector3d& offset_W, double slack) {
    for (const Eigen::Vector3d& p_G : checker_.gripper().SurfaceSamples(width)) {
      add({held_.X_OG() * (p_G + shift_G), offset_W, false, slack});
    }
  };
  const auto add_object = [&](const Eigen::Vector3d& offset_W, double slack) {
    if (!options_.object) return;
    for (const Eigen::Vector3d& p_O : options_.object->samples_O()) {
      add({p_O, offset_W, true, slack});
    }
  };
  add_gripper(gripper_.width, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0);
  add_object(Eigen::Vector3d::Zero(), 0);
  if (motions_.checker) {
    const MotionSettings& m = motions_.checker->settings();
    const double slack = 0.5 * options_.motion_spacing;
    for (double s : motions_.leg_offsets) {
      add_gripper(gripper_.width, Eigen::Vector3d::Zero(), -s * m.place_direction, slack);
      add_object(-s * m.place_direction, slack);
    }
    for (double s : motions_.retreat_offsets) {
      add_gripper(motions_.released->width, -s * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(),
                  slack);
    }
  }
  return *points_;
}

double PlacementProblem::MotionBound(const Point& point, const Eigen::VectorXd& centre,
                                     const Eigen::VectorXd& half) const {
  Eigen::Vector3d y = set_.nominal() * point.p_O;  // y_0 = N p_O, at the centre from here on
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
  return D;  // a constant offset moves with the point: the same bound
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

const SignedDistanceField& PlacementProblem::FieldOf(const Point& point) const {
  if (!point.object) return *field_;
  return options_.object_field ? *options_.object_field : options_.object->field();
}

double PlacementProblem::Threshold(const Point& point, const Eigen::Vector3d& q_W) const {
  double threshold = options_.buffer + point.slack;
  if (point.object) {
    const ObjectClearanceChecker& object = *options_.object;
    threshold += object.settings().margin + object.covering_radius();
    if (object.mode() == ClearanceMode::kConservative) threshold += object.field().ErrorBound(q_W);
    return threshold;
  }
  threshold += checker_.d_safe() + checker_.covering_radius();
  if (checker_.mode() == ClearanceMode::kConservative)
    threshold += checker_.field().ErrorBound(q_W);
  return threshold;
}

void PlacementProblem::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values,
                                   Eigen::MatrixXd* jacobian) const {
  const std::vector<Point>& points = Points();
  const int n = num_parameters(), m = static_cast<int>(points.size());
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
    const Point& point = points[j];
    const Eigen::Vector3d y = X_WOf * point.p_O, q = y + point.offset_W;
    const SignedDistanceField& field = FieldOf(point);
    const double f = jacobian ? field.DistanceAndGradient(q, &g) : field.Distance(q);
    (*values)[j] = f - Threshold(point, q) - t;
    if (!jacobian) continue;
    const Eigen::Vector3d q_cross_g = y.cross(g);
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
  for (const Point& point : Points()) {
    const Eigen::Vector3d q = X_WOf * point.p_O + point.offset_W;
    smallest = std::min(smallest, FieldOf(point).Distance(q) - Threshold(point, q));
  }
  evaluations_ += num_constraints();
  return smallest;
}

double PlacementProblem::SoftMinimum(const Eigen::VectorXd& x, Eigen::VectorXd* gradient,
                                     double* smallest) const {
  Eigen::VectorXd values;
  Eigen::MatrixXd jacobian;
  Constraints(x, &values, gradient ? &jacobian : nullptr);
  const Eigen::Index m = values.size();
  if (m == 0) {
    if (gradient) gradient->setZero(num_variables());
    if (smallest) *smallest = std::numeric_limits<double>::infinity();
    return 0;
  }
  const double lowest = values.minCoeff();
  if (smallest) *smallest = lowest;
  const double rho = std::max(std::log(static_cast<double>(m)), 1e-3) / kSoftMinimumError;
  const Eigen::ArrayXd weights = (-rho * (values.array() - lowest)).exp();
  const double sum = weights.sum();
  if (gradient) *gradient = jacobian.transpose() * weights.matrix() / sum;
  return lowest - std::log(sum) / rho;
}

double PlacementProblem::VerifiedClearance(const Eigen::VectorXd& theta) const {
  return checker_.Clearance(gripper_, GripperPose(theta), &evaluations_);
}

std::string PlacementProblem::VerificationFailure(const Eigen::VectorXd& theta) const {
  if (theta.size() != num_parameters() || !theta.allFinite()) return "θ is not a finite point";
  if ((theta.array() < set_.LowerBounds().array()).any() ||
      (theta.array() > set_.UpperBounds().array()).any()) {
    return "θ is outside the ranges";
  }
  const Eigen::Isometry3d X_WGf = GripperPose(theta);
  if (!checker_.IsClear(gripper_, X_WGf, &evaluations_, &hint_)) return "g_f is not clear";
  if (options_.object && !options_.object->Check(ObjectPose(theta)).clear) {
    return "the object is blocked at x_f or along its place leg";
  }
  if (motions_.checker) {
    const SegmentClearance leg = motions_.checker->PlaceLeg(gripper_, X_WGf);
    evaluations_ += leg.queries;
    if (!leg.clear) return "the place leg is blocked";
    const SegmentClearance retreat = motions_.checker->Retreat(*motions_.released, X_WGf);
    evaluations_ += retreat.queries;
    if (!retreat.clear) return "the retreat is blocked";
  }
  return {};
}

namespace {

// Adds s − h, s and s + h, within (0, length], to `offsets`; true when one was new.
bool AddAround(double s, double h, double length, std::vector<double>* offsets) {
  bool added = false;
  for (double t : {s - h, s, s + h}) {
    t = std::clamp(t, std::min(h, length), length);
    const bool known = std::any_of(offsets->begin(), offsets->end(),
                                   [&](double o) { return std::abs(o - t) < 0.25 * h; });
    if (known) continue;
    offsets->push_back(t);
    added = true;
  }
  return added;
}

}  // namespace

bool ConstrainMotions(const PlacementProblem& problem, const Eigen::VectorXd& theta,
                      PlacementMotions* motions) {
  if (!motions->checker || theta.size() != problem.num_parameters() || !theta.allFinite()) {
    return false;
  }
  const MotionSettings& m = motions->checker->settings();
  const double h = problem.options().motion_spacing;
  // Only a blocked motion is constrained here: g_f or the object at x_f blocked is not.
  if (problem.VerifiedClearance(theta) < problem.d_safe()) return false;
  const ObjectClearanceChecker* object = problem.options().object;
  const ObjectClearance o =
      object ? object->Check(problem.ObjectPose(theta)) : ObjectClearance{true};
  if (!o.clear && !std::isfinite(o.leg_blocked_at)) return false;
  const Eigen::Isometry3d g_f = problem.GripperPose(theta);
  // A pose at u along the leg is s = (1 − u)·place_leg back from g_f; along the retreat, u·retreat.
  const SegmentClearance leg = motions->checker->PlaceLeg(problem.prepared_gripper(), g_f);
  if (!leg.clear) {
    return AddAround((1 - leg.blocked_at) * m.place_leg, h, m.place_leg, &motions->leg_offsets);
  }
  const SegmentClearance retreat = motions->checker->Retreat(*motions->released, g_f);
  if (!retreat.clear) {
    return AddAround(retreat.blocked_at * m.retreat, h, m.retreat, &motions->retreat_offsets);
  }
  if (!o.clear) {
    return AddAround((1 - o.leg_blocked_at) * m.place_leg, h, m.place_leg, &motions->leg_offsets);
  }
  return false;
}

}  // namespace placegrasp
