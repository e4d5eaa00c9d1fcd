#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/placement/clearance.h"
#include "core/placement/placing_set.h"

namespace placegrasp {

/// A box of placing parameters, C = {θ : |θ_i − centre_i| ≤ half_i}.
struct ParameterCell {
  Eigen::VectorXd centre, half;
  /// The whole range of a parametrised set. @pre set.parametrised().
  static ParameterCell Whole(const PlacingSet& set);
};

/// How far points can move while θ ranges over a cell, and what that bounds.
///
/// Let S_f be parametrised, X(θ) = M_k(θ_k) ⋯ M_1(θ_1) · N (placing_set.h), c the cell's centre
/// and h its half widths. A point fixed in the object, q_O, is at q(θ) = X(θ)·q_O.
///
/// (K1) Reach. Setting the parameters to the centre's one at a time, innermost first,
/// telescopes q(θ) − q(c) into k differences; the factors outside the one changed are rigid
/// motions, which keep lengths, so
///     |q(θ) − q(c)| ≤ Σ_i |M_i(θ_i)·w_i − M_i(c_i)·w_i|,  w_i = M_{i−1}(c_{i−1}) ⋯ M_1(c_1)·N·q_O.
/// A linear factor moves w_i by |θ_i − c_i| ≤ h_i; a rotation moves it along a chord,
/// 2·sin(|θ_i − c_i|/2)·ρ_i ≤ h_i·ρ_i, with ρ_i the distance of w_i from the factor's axis.
/// Every point within r of q is within r of it at every stage (the maps are rigid), so its ρ_i
/// is at most ρ_i + r:
///     |q'(θ) − q'(c)| ≤ R(q, r) := Σ_linear h_i + Σ_rotation h_i·(ρ_i(q) + r)   (|q' − q| ≤ r).
///
/// (K2) A lower bound over the cell. The gripper at g(θ) = X(θ)·x0⁻¹·g0 (Eq. 1b) moves each of
/// its points as an object point. For a node of the gripper's sample tree (centre m, radius ρ),
/// every surface point it covers lies within ρ + r_c of m, so with d* 1-Lipschitz and bound H of
/// clearance.h at g(c):
///     d*(q(θ)) ≥ d*(q(c)) − R(m, ρ + r_c) ≥ NodeBound(node, g(c)) − R(m, ρ + r_c),
/// and the same for a sample p with ρ = 0. As in bound H, a node's term is the larger of its own
/// and the smaller of its children's, a leaf's the larger of its own and its samples' smallest;
/// the root's term K bounds the clearance of every gripper surface point at every θ ∈ C.
///
/// (K3) Part (b) of bound C over the cell. If K > 0, no gripper surface point meets the
/// environment at any θ ∈ C. C is connected and g(θ) continuous, so no environment piece can
/// enter or leave the gripper within C. If none is inside at the centre (EnvironmentInside),
/// none is anywhere in C, and φ(g(θ)) ≥ K for every θ ∈ C. In conservative mode this is a
/// certificate, as bound C is at one pose. In nominal mode it is the same arithmetic on raw values.
///
/// (K4) An upper bound of the best clearance over the cell. A pose clears only when the gripper
/// and the environment are disjoint, and then φ is at most the distance of any gripper surface
/// point from the environment. So for every sample p and every θ ∈ C,
///     φ(g(θ)) ≤ max(d*(p(θ)), 0) ≤ max(U(p(c)) + R(p, 0), 0),
/// with U the field's UpperBound (signed_distance_field.h). When min over p of U(p(c)) + R(p, 0)
/// is below d_safe, no θ ∈ C clears: the cell is rejected for the continuous set, not only at
/// samples (at d_safe = 0: at every θ a sample lies strictly inside the environment). Fields
/// without an upper bound (U = +∞, sensed ones) reject nothing.
class CellReach {
 public:
  /// @pre set.parametrised(), cell sizes equal set.dimension(), half widths ≥ 0.
  CellReach(const PlacingSet& set, const ParameterCell& cell);

  /// R(q, r) of (K1) for the point whose position at the cell's centre is q_W.
  double Reach(const Eigen::Vector3d& q_W, double radius) const;
  /// The least R(p, 0) of any point p within `radius` of q_W: Σ_linear h_i +
  /// Σ_rotation h_i·max(ρ_i(q) − radius, 0), since ρ_i(p) ≥ ρ_i(q) − |p − q| at every stage.
  double MinimumReach(const Eigen::Vector3d& q_W, double radius) const;
  /// X(c), the placement at the cell's centre.
  const Eigen::Isometry3d& centre_pose() const { return X_WOc_; }

 private:
  struct Factor {
    bool rotation = false;
    Eigen::Vector3d axis, point;
    double half = 0;
    Eigen::Isometry3d at_centre;  // M_i(c_i)
  };
  double ReachWith(const Eigen::Vector3d& q_W, double offset) const;

  Eigen::Isometry3d to_nominal_input_;  // N · X(c)⁻¹: world at the centre → N·q_O
  std::vector<Factor> factors_;         // innermost first
  Eigen::Isometry3d X_WOc_;
};

/// K of (K2) for the gripper at g(θ) = X(θ)·X_OG, θ in the reach's cell (X_OG = x0⁻¹·g0),
/// when (K3) holds: a lower bound of φ over the whole cell. −∞ when K ≤ 0 or an environment
/// piece lies inside the gripper at the centre, since (K3) then proves nothing.
double CellClearanceLowerBound(const ClearanceChecker& checker, const PreparedGripper& gripper,
                               const CellReach& reach, const Eigen::Isometry3d& X_OG);

/// Whether (K4) proves that no θ in the reach's cell clears `threshold` (d_safe): some sample's
/// U(p(c)) + R(p, 0) is below it. Stops at the first such sample, visiting the tree's nodes
/// nearest the environment first.
bool CellCannotClear(const SignedDistanceField& field, const PreparedGripper& gripper,
                     const CellReach& reach, const Eigen::Isometry3d& X_OG, double threshold);

}  // namespace placegrasp
