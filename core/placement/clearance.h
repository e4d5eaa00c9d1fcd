#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/grasps/gripper.h"
#include "core/grasps/sample_tree.h"
#include "core/sdf/signed_distance_field.h"
#include "core/util/enum_names.h"

namespace placegrasp {

class GridSdf;

/// conservative: "clear" guarantees the exact clearance ≥ d_safe (bound C below).
/// nominal: raw field values at the samples; faster decisions that may be wrong near thin
/// features, sharp corners or where samples straddle a small part.
enum class ClearanceMode { kConservative, kNominal };

inline constexpr EnumName<ClearanceMode> kClearanceModeNames[] = {
    {ClearanceMode::kConservative, "conservative"}, {ClearanceMode::kNominal, "nominal"}};
inline const char* ToString(ClearanceMode mode) { return NameOf(kClearanceModeNames, mode); }
/// @throws std::invalid_argument for anything but "conservative" or "nominal".
inline ClearanceMode ClearanceModeFromString(const std::string& name) {
  return ValueOf(kClearanceModeNames, name, "clearance mode");
}

/// Above this [m] a clearance margin is a unit error (5 written for 5 mm).
inline constexpr double kMaxDSafe = 1.0;

/// The rule for d_safe (Eq. 1c, 1d), wherever it is given: a length in [0, kMaxDSafe].
/// @throws InvalidField("d_safe", ...) otherwise.
void CheckDSafe(double d_safe);

/// The gripper at one grasp's width, prepared once per grasp: its surface samples p_Gj in a
/// bounding-ball hierarchy, and the pieces' own exact SDF. (GripperModel::SurfaceSamples gives
/// the same samples in their own order; sorting them per grasp is what preparing avoids.)
struct PreparedGripper {
  double width = 0;
  SampleTree tree;
  GripperSdf field;
};

/// The surface sample that last proved one grasp's gripper not clear, to be tried first at the
/// grasp's next pose (ClearanceChecker::IsClear): neighbouring placements of a grasp mostly
/// collide where the last one did. One per grasp and thread; −1: none yet.
struct CollisionHint {
  int sample = -1;
};

/// Decides φ(O_G, O_e) ≥ d_safe for gripper poses X_WG (Eq. 1c at g0, Eq. 1d at g_f).
///
/// Bound C (conservative mode). Let d* be the exact signed distance to the environment, f the
/// field used (grid or exact) with f(p) − ErrorBound(p) ≤ d*(p) wherever that left side is ≥ 0
/// (grid_sdf.h, bound G; exact fields have ErrorBound 0), and r_c the samples' covering radius.
/// (a) Every point q of the gripper surface has a sample p_j with |q − p_j| ≤ r_c, and d* is
///     1-Lipschitz, so d*(q) ≥ d*(p_j) − r_c ≥ min_j [f(p_j) − ErrorBound(p_j)] − r_c =: B.
/// (b) If B ≥ d_safe ≥ 0 the gripper surface does not meet the environment, so each connected
///     piece of the environment lies wholly outside or wholly inside the gripper. A piece
///     inside would contain its representative point (environment.h), whose distance to the
///     gripper's pieces would then be < 0; when no such point is found, no piece is inside.
/// (a) and (b) give: the gripper and the environment are disjoint and every gripper point is
/// at least B from the environment, i.e. φ ≥ B ≥ d_safe. Nominal mode uses B' = min_j f(p_j).
///
/// Early out (both modes): the gripper lies in a sphere (c, R); if f(c) − ErrorBound(c) − R ≥
/// d_safe the whole sphere, hence the gripper, is clear and no sample is evaluated.
///
/// Hierarchy (bound H). Each node of the samples' tree (sample_tree.h) holds samples within ρ
/// of its centre c, so every surface point q they cover has |q − c| ≤ ρ + r_c, and by
/// 1-Lipschitz d*(q) ≥ f(c) − ErrorBound(c) − ρ − r_c =: L(node). A node's clearance is
/// max(L(node), min over its children), a leaf's max(L, min_j [f(p_j) − ErrorBound(p_j)] − r_c):
/// each term a lower bound of the clearance of the points it covers, and every surface point is
/// covered by some leaf. IsClear stops at the first node whose L reaches d_safe, visiting the
/// child with the lower L first (collisions are found sooner). Nominal mode uses the same
/// recursion with raw values and r_c = 0.
class ClearanceChecker {
 public:
  /// @throws InvalidField when d_safe breaks CheckDSafe.
  ClearanceChecker(std::shared_ptr<const SignedDistanceField> field,
                   std::vector<Eigen::Vector3d> environment_points, const GripperModel& gripper,
                   ClearanceMode mode, double d_safe);

  PreparedGripper Prepare(double width) const;

  /// The clearance estimate: max(sphere bound, bound H over the tree), which is ≥ B (B' in
  /// nominal mode); when an environment point lies inside the gripper, the (negative) depth of
  /// the deepest one. IsClear(...) == (Clearance(...) ≥ d_safe). Evaluates every sample and
  /// node. `queries` (optional) is incremented by the number of field queries.
  double Clearance(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG,
                   long* queries = nullptr) const;

  /// Clearance(...) ≥ d_safe, with early outs (sphere test; tree nodes clear as a whole; first
  /// failing sample).
  ///
  /// With a hint (conservative mode only), the hinted sample p is tried first: when the field's
  /// upper bound of the true distance at p (GridSdf::BandUpperBound, or the field's own) is below
  /// d_safe, then φ ≤ d*(p) < d_safe, so bound C cannot clear the pose and the answer is false
  /// after one query, the verdict the full check would give. A pose found not clear leaves its
  /// failing sample in the hint. Nominal mode clears poses the truth may not, so it ignores hints.
  bool IsClear(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG,
               long* queries = nullptr, CollisionHint* hint = nullptr) const;

  /// L(node) of bound H at the gripper pose: a lower bound of the clearance of every surface
  /// point the node covers.
  double NodeBound(const SampleTree::Node& node, const Eigen::Isometry3d& X_WG) const;
  /// The same for the points one sample covers: f(p_W) − ErrorBound(p_W) − r_c (raw in
  /// nominal mode).
  double SampleBound(const Eigen::Vector3d& p_G, const Eigen::Isometry3d& X_WG) const;
  /// Part (b) of bound C: whether some environment piece's representative point lies inside the
  /// gripper at X_WG.
  bool EnvironmentInside(const PreparedGripper& gripper, const Eigen::Isometry3d& X_WG) const;

  ClearanceMode mode() const { return mode_; }
  double d_safe() const { return d_safe_; }
  double covering_radius() const { return covering_radius_; }
  const GripperModel& gripper() const { return gripper_; }
  const SignedDistanceField& field() const { return *field_; }

 private:
  double SampleValue(const Eigen::Vector3d& p_W) const;
  /// An upper bound of the true distance at p_W that costs one grid lookup (+∞ where none).
  double QuickUpperBound(const Eigen::Vector3d& p_W) const;
  struct Children;
  Children OrderedChildren(const SampleTree& tree, const SampleTree::Node& node,
                           const Eigen::Isometry3d& X_WG, long* count) const;
  /// The node's value of bound H where it is below `cutoff`, else some value ≥ cutoff.
  double NodeClearance(const SampleTree& tree, int node, double bound, double cutoff,
                       const Eigen::Isometry3d& X_WG, long* count) const;
  /// `failed` receives the sample that fails, when one does.
  bool NodeClear(const SampleTree& tree, int node, double bound, const Eigen::Isometry3d& X_WG,
                 long* count, int* failed) const;
  /// Most negative distance of an environment point inside the gripper, or +inf.
  double DeepestEnvironmentPoint(const PreparedGripper& gripper,
                                 const Eigen::Isometry3d& X_WG) const;

  std::shared_ptr<const SignedDistanceField> field_;
  const GridSdf* grid_;  // field_ when it is a grid (the hot loop calls it directly), else null
  std::vector<Eigen::Vector3d> environment_points_;
  GripperModel gripper_;
  // Each rigid group's sample tree at the narrowest opening, moved with the group at other
  // widths, and a piece of each group whose motion it shares.
  std::vector<GripperPiece> reference_pieces_;
  std::vector<SampleTree> group_trees_;
  std::vector<int> group_pieces_;
  ClearanceMode mode_;
  double d_safe_;
  double covering_radius_;  // r_c in conservative mode, 0 in nominal mode
};

}  // namespace placegrasp
