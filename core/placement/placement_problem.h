#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/grasps/held_grasp.h"
#include "core/placement/clearance.h"
#include "core/placement/grasp_motions.h"
#include "core/placement/object_clearance.h"
#include "core/placement/placing_set.h"

namespace placegrasp {

/// What a solver optimises over the placing parameters θ (all in minimisation form).
///  kFeasibility:        0; any θ with every c_j(θ) ≥ 0.
///  kMaxMargin:          max t s.t. c_j(θ) ≥ t (epigraph form: variables [θ; t], t ≤ margin_cap).
///  kClosestToPreferred: ½ Σ_i ((θ_i − θ*_i) / range_i)², ranges making metres and radians
///                       comparable, s.t. c_j(θ) ≥ 0.
enum class PlacementObjective { kFeasibility, kMaxMargin, kClosestToPreferred };
inline constexpr EnumName<PlacementObjective> kPlacementObjectiveNames[] = {
    {PlacementObjective::kFeasibility, "feasibility"},
    {PlacementObjective::kMaxMargin, "max-margin"},
    {PlacementObjective::kClosestToPreferred, "closest"}};
inline const char* ToString(PlacementObjective objective) {
  return NameOf(kPlacementObjectiveNames, objective);
}
/// @throws std::invalid_argument for a name other than feasibility, max-margin, closest.
inline PlacementObjective PlacementObjectiveFromString(const std::string& name) {
  return ValueOf(kPlacementObjectiveNames, name, "objective");
}

struct PlacementProblemOptions {
  PlacementObjective objective = PlacementObjective::kMaxMargin;
  /// Upper bound of t for kMaxMargin [m]: the solver may stop improving once every constraint
  /// has this much to spare (infinity: the true maximum margin).
  double margin_cap = 0.002;
  /// Clearance [m] the constraints ask beyond the verifying checker's bound: the solver's C1
  /// field and the checker's trilinear one differ by their interpolation errors, so an answer
  /// on the constraint boundary could fail verification by a hair.
  double buffer = 5e-4;
  /// Constraints that stay more than this [m] above where they could matter (0, or t's cap for
  /// kMaxMargin) everywhere in the ranges, by the motion bound in the class comment, are
  /// dropped; infinity keeps every point. Verification still checks every sample.
  double prune_beyond = 0.01;
  /// θ* for kClosestToPreferred; empty means the centre of every range.
  Eigen::VectorXd preferred;
  /// Optional object–environment clearance (DESIGN §1, off by default; object_clearance.h):
  /// its surface samples become constraints over its own field, and its certified check at x_f
  /// and along the place leg is part of the verification. Must outlive the problem.
  const ObjectClearanceChecker* object = nullptr;
  /// The field the object's constraints read (normally the C1 interpolant of the object
  /// checker's grid); null: the checker's own.
  std::shared_ptr<const SignedDistanceField> object_field;
  /// The motions' constrained poses (PlacementMotions) are added this far apart [m] around a
  /// blocked one, and each asks half of it more (bound S's h/2 at the samples).
  double motion_spacing = 0.005;
  /// @throws InvalidField naming the field that is wrong.
  void Validate() const;
  /// Validate(), and `preferred` against a set of `dimension` parameters.
  void Validate(int dimension) const;
};

/// The motions a placement must clear besides g_f (grasp_motions.h): with a checker, the place
/// leg and the retreat are part of the verification, and the poses at `leg_offsets` s back
/// along the leg (the gripper and, with object clearance, the object moved by −s·place_direction)
/// and at `retreat_offsets` s along the retreat (the released gripper moved by −s·z_G) are
/// constraints. ConstrainMotions adds the offsets where a verification found a motion blocked
/// (the exchange method for the motions' continuum of poses). `checker` and `released` (the
/// gripper open for the retreat, MotionChecker::Released) must outlive the problem.
struct PlacementMotions {
  const MotionChecker* checker = nullptr;
  const PreparedGripper* released = nullptr;
  std::vector<double> leg_offsets, retreat_offsets;  ///< [m], in (0, length]
};

/// The largest margin SoftMinimum gives up below the smallest constraint [m].
inline constexpr double kSoftMinimumError = 0.0005;

/// One grasp's placement problem (Eq. 1b, 1d, 1e) over a parametrised placing set, as a smooth
/// nonlinear program that knows no solver (DESIGN §7):
///
///   variables  x = θ (or [θ; t] for kMaxMargin), θ within the set's ranges;
///   constraints c_j(θ) = f(X_WOf(θ) · p_Oj) − threshold_j ≥ 0 (minus t in epigraph form),
///
/// where p_Oj are the gripper's surface samples carried into the object frame by the grasp,
/// X_O0G = X_WO0⁻¹ · X_WG0 (non-slippage, Eq. 1b), and optionally object surface samples.
/// For gripper points threshold_j = d_safe + r_c + e(q_j) + buffer with r_c and e the
/// verifying checker's covering radius and field error bound (both 0 in nominal mode), so
/// c_j ≥ 0 at every sample is the sample form of the checker's bound C with a buffer; object
/// points read the object checker's field with its margin, r_o and error bound instead.
/// Motions add copies of points moved by a constant world offset o_j: the gripper and object
/// points at the leg offsets s back along the place leg (o_j = −s·place_direction), and the
/// released gripper's points at the retreat offsets back along its −z_G (fixed in G, so carried
/// like the gripper's own), each with motion_spacing/2 more threshold. f is `field` (normally the
/// C1 CubicGridSdf: continuous gradients) and may differ from the checker's field by its
/// interpolation error, which is why every answer is verified by `VerifiedClearance` before it is
/// called feasible.
///
/// Gradients are exact: a point y = X_WOf(θ)·p_O moves by dy/dθ_i = ω_i × y + v_i for the
/// world twist [ω_i; v_i] = J.col(i) of the set (placing_set.h), and q = y + o_j with it, so
/// ∂c_j/∂θ_i = ∇f(q)ᵀ(ω_i × y + v_i) = (y × ∇f(q))ᵀ ω_i + ∇f(q)ᵀ v_i.
///
/// Pruning. Over the ranges, a point moves at most D from where it is at the centre θ_c:
/// with y_l = M_l ⋯ M_1 N p_O, factor l moves it at speed |ω_l × y_l + v_l|, which is 1 for
/// a slide and the distance to the axis for a rotation (kept by the rotation itself), so
/// S_l ≤ dist_l(y_{l−1}(θ_c)) + D_{l−1} and D_l = D_{l−1} + (range_l / 2)·S_l. For a
/// 1-Lipschitz f, c_j(θ) ≥ c_j(θ_c) − D, so a point with c_j(θ_c) − D > prune_beyond +
/// (margin cap) can never bind and is left out. The C1 field is Lipschitz only up to its
/// interpolation error, far below the default 1 cm; the verification sees every sample.
///
/// Not thread-safe (it counts evaluations, gathers its points at first use and keeps a collision
/// hint); use one problem per thread.
class PlacementProblem {
 public:
  /// @pre `checker` and `gripper` outlive the problem; `gripper` was prepared by `checker`.
  /// @throws std::invalid_argument when the set is not parametrised or the options are wrong.
  PlacementProblem(const PlacingSet& set, const Eigen::Isometry3d& X_WO0,
                   const Eigen::Isometry3d& X_WG0, const ClearanceChecker& checker,
                   const PreparedGripper& gripper, std::shared_ptr<const SignedDistanceField> field,
                   PlacementProblemOptions options = {}, PlacementMotions motions = {});

  int num_parameters() const { return set_.dimension(); }
  int num_variables() const { return num_parameters() + (epigraph() ? 1 : 0); }
  int num_constraints() const { return static_cast<int>(Points().size()); }
  /// Gripper, object and motion sample points before pruning.
  int num_points() const {
    Points();
    return total_points_;
  }
  bool epigraph() const { return options_.objective == PlacementObjective::kMaxMargin; }
  const PlacementProblemOptions& options() const { return options_; }
  const PlacingSet& placing_set() const { return set_; }

  /// Variable bounds: the set's ranges, and t ∈ [−∞, margin_cap] (−1e20 stands for −∞).
  Eigen::VectorXd VariableLowerBounds() const;
  Eigen::VectorXd VariableUpperBounds() const;
  /// The variables at θ: θ itself, with t = min(min_j c_j(θ), margin_cap) appended for the
  /// epigraph, so the start is feasible for the epigraph's constraints.
  Eigen::VectorXd InitialPoint(const Eigen::VectorXd& theta) const;
  Eigen::VectorXd Theta(const Eigen::VectorXd& x) const { return x.head(num_parameters()); }
  /// The centre of every range.
  Eigen::VectorXd CentreTheta() const;

  /// The objective (minimised) and its gradient with respect to x (optional).
  double Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;

  /// c(x) ≥ 0 (m values) and the dense m × num_variables() Jacobian (optional); each row has
  /// num_parameters() entries (+1 for t), the structure Ipopt's sparse format states.
  void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values,
                   Eigen::MatrixXd* jacobian = nullptr) const;

  /// min_j c_j(θ) without t: ≥ 0 exactly when θ satisfies every constraint.
  double SmallestConstraint(const Eigen::VectorXd& theta) const;

  /// All constraints as one, for solvers whose cost grows with their number (MMA, CCSAQ and
  /// Ipopt solve a subproblem or a KKT system of that size per iteration): the
  /// Kreisselmeier–Steinhauser soft minimum of c(x),
  ///   s(x) = c_min − (1/ρ) ln Σ_j exp(−ρ (c_j − c_min)),   c_min − ln(m)/ρ ≤ s ≤ c_min,
  /// with ρ = ln(m) / kSoftMinimumError, so s ≥ 0 implies every c_j ≥ 0 at the price of at most
  /// kSoftMinimumError of margin. ∇s = Σ_j w_j ∇c_j with w_j = exp(−ρ (c_j − c_min)) / Σ_k w_k
  /// (optional). `smallest` (optional) receives c_min. Without constraints: 0, a zero gradient
  /// and c_min = +∞, as SmallestConstraint.
  double SoftMinimum(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr,
                     double* smallest = nullptr) const;

  Eigen::Isometry3d ObjectPose(const Eigen::VectorXd& theta) const { return set_.Pose(theta); }
  Eigen::Isometry3d GripperPose(const Eigen::VectorXd& theta) const {
    return held_.GripperAt(set_.Pose(theta));
  }

  /// The verifying checker's clearance at g_f(θ) (Clearance in clearance.h, conservative in
  /// conservative mode).
  double VerifiedClearance(const Eigen::VectorXd& theta) const;
  /// Empty when θ is verified feasible, else what refused it: θ outside the ranges, g_f not
  /// clear (the checker's IsClear, == VerifiedClearance ≥ d_safe), the object blocked at x_f
  /// or along its leg, or a blocked place leg or retreat.
  std::string VerificationFailure(const Eigen::VectorXd& theta) const;
  bool VerifiedFeasible(const Eigen::VectorXd& theta) const {
    return VerificationFailure(theta).empty();
  }
  double d_safe() const { return checker_.d_safe(); }
  const PreparedGripper& prepared_gripper() const { return gripper_; }

  /// Field queries so far (constraints and verification).
  long sdf_evaluations() const { return evaluations_; }

 private:
  // A constraint's point: p_O carried to world, then moved by offset_W; `slack` is the
  // threshold added for the motion samples' spacing.
  struct Point {
    Eigen::Vector3d p_O, offset_W;
    bool object;
    double slack;
  };
  double Threshold(const Point& point, const Eigen::Vector3d& q_W) const;
  const SignedDistanceField& FieldOf(const Point& point) const;
  /// How far a point can move from its place at the centre θ_c of the ranges (D above);
  /// `half` holds the ranges' half widths.
  double MotionBound(const Point& point, const Eigen::VectorXd& centre,
                     const Eigen::VectorXd& half) const;
  /// The constraint points, gathered and pruned at first use: a search that only verifies (the
  /// hybrid's seeds) never pays for them.
  const std::vector<Point>& Points() const;

  PlacingSet set_;
  HeldGrasp held_;  // Eq. 1b
  const ClearanceChecker& checker_;
  const PreparedGripper& gripper_;
  std::shared_ptr<const SignedDistanceField> field_;
  PlacementProblemOptions options_;
  PlacementMotions motions_;
  mutable std::optional<std::vector<Point>> points_;
  mutable int total_points_ = 0;
  mutable long evaluations_ = 0;
  mutable CollisionHint hint_;  // the verification's, from one θ to the next
};

/// After `problem` refused θ: adds to `motions` the offsets around where the place leg (or else
/// the retreat, or the object's leg) of θ's placement is blocked, the blocked pose and its
/// neighbours motion_spacing before and after it. False when nothing new can be added (θ's g_f
/// or object at x_f is what is blocked, or those offsets are in already).
bool ConstrainMotions(const PlacementProblem& problem, const Eigen::VectorXd& theta,
                      PlacementMotions* motions);

}  // namespace placegrasp
