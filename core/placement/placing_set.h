#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace placegrasp {

/// One world-frame rigid motion with one parameter θ ∈ [lower, upper] (DESIGN §2):
/// `linear` translates by θ along the unit axis; `rotation` turns by θ about the unit axis
/// through `point`.
struct PlacingFactor {
  enum class Kind { kLinear, kRotation };
  Kind kind = Kind::kLinear;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double lower = 0, upper = 0;
  double step = 0;  ///< default sampling resolution

  Eigen::Isometry3d Motion(double theta) const;
  /// The motion's world twist [ω; v] (constant in θ): d/dθ M(θ) = [ξ]^ · M(θ).
  Eigen::Matrix<double, 6, 1> Twist() const;
  /// Evenly spaced samples from lower to upper, both included, spacing ≤ step.
  std::vector<double> Samples(double step) const;
  /// @throws std::invalid_argument naming `what` for a non-unit/NaN axis, an empty or reversed
  /// range, or a non-positive step.
  void Validate(const std::string& what) const;
};

/// The rule for a sampling step, wherever it is given (a factor's `step:`, --step-linear, a
/// solver's discrete steps): positive and finite.
/// @throws InvalidField(field, "must be positive, got V") otherwise.
void CheckStep(double step, const std::string& field);

/// One sampled placement: its parameters (empty for a pose list) and X_WOf.
struct Placement {
  Eigen::VectorXd theta;
  Eigen::Isometry3d X_WOf;
  int index = 0;  ///< position in the sampled list (or in the pose list)
};

/// The grid product of per-factor values, walked in PlacingSet::Sample's order (the first factor
/// fastest) one θ at a time, so that a search which may stop early builds no pose it does not
/// check.
class ThetaGrid {
 public:
  /// @throws std::invalid_argument when a factor has no values.
  explicit ThetaGrid(std::vector<std::vector<double>> axes);
  /// Writes the next θ; false once every θ was given.
  bool Next(Eigen::VectorXd* theta);
  size_t size() const;

 private:
  std::vector<std::vector<double>> axes_;
  std::vector<size_t> counter_;
  bool done_ = false;
};

/// The task constraint x_f ∈ S_f (Eq. 1e): either parametrised,
///   X_WOf(θ) = M_k(θ_k) ⋯ M_1(θ_1) · N,
/// or a discrete list of poses (e.g. predicted by a learned model).
/// Most placements one sampling of a placing set may give (about 200 MB of poses): Sample(),
/// Grid() and SampleCount() refuse more, saying which steps to enlarge.
inline constexpr double kMaxPlacements = 1e6;

class PlacingSet {
 public:
  static PlacingSet Parametrised(const Eigen::Isometry3d& nominal,
                                 std::vector<PlacingFactor> factors);
  static PlacingSet Discrete(std::vector<Eigen::Isometry3d> poses);

  bool parametrised() const { return poses_.empty(); }
  int dimension() const { return static_cast<int>(factors_.size()); }
  const std::vector<PlacingFactor>& factors() const { return factors_; }
  const Eigen::Isometry3d& nominal() const { return nominal_; }
  const std::vector<Eigen::Isometry3d>& poses() const { return poses_; }

  /// X_WOf(θ). @pre parametrised() and θ.size() == dimension().
  Eigen::Isometry3d Pose(const Eigen::VectorXd& theta) const;

  /// World-frame twist Jacobian J (6 × dimension): δX_WOf ≈ [J δθ]^ · X_WOf, so a point
  /// q = X_WOf · q_O moves by dq/dθ_i = ω_i × q + v_i with [ω_i; v_i] = J.col(i).
  /// Column i is Ad(M_k ⋯ M_{i+1}) applied to factor i's twist. @pre parametrised().
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jacobian(const Eigen::VectorXd& theta) const;

  /// Every placement of the set: the grid product of each factor's samples at `steps`
  /// (one per factor; empty = each factor's own step), the first factor varying fastest;
  /// or the pose list as it is.
  /// @throws std::invalid_argument for a wrong number of steps or a non-positive step.
  std::vector<Placement> Sample(const std::vector<double>& steps = {}) const;

  /// The θ of Sample(steps), one at a time. @pre parametrised().
  /// @throws std::invalid_argument for a wrong number of steps, a non-positive step, or more
  /// than kMaxPlacements θ.
  ThetaGrid Grid(const std::vector<double>& steps = {}) const;

  /// Number of placements Sample(steps) returns, without building them.
  /// @throws std::invalid_argument when it exceeds kMaxPlacements.
  size_t SampleCount(const std::vector<double>& steps = {}) const;

  /// Lower and upper parameter bounds. @pre parametrised().
  Eigen::VectorXd LowerBounds() const;
  Eigen::VectorXd UpperBounds() const;

 private:
  Eigen::Isometry3d nominal_ = Eigen::Isometry3d::Identity();
  std::vector<PlacingFactor> factors_;
  std::vector<Eigen::Isometry3d> poses_;
};

/// Adjoint of a rigid transform acting on twists [ω; v].
Eigen::Matrix<double, 6, 6> Adjoint(const Eigen::Isometry3d& X);

}  // namespace placegrasp
