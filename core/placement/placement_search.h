#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>

#include "core/grasps/grasp.h"
#include "core/placement/clearance.h"
#include "core/placement/grasp_motions.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// How one grasp's search for x_f ended. Only kFeasible makes the grasp task-feasible, and only
/// with a witness the search's verifying check accepted.
enum class SearchStatus {
  kFeasible,                ///< a placement that passed the verifying clearance check
  kInfeasible,              ///< no placement found (every sample refused, or a local optimum)
  kRejectedByVerification,  ///< the backend's point met its constraints; the check refused it
  kLimitReached,            ///< iteration or time cap hit before a feasible point was found
  kFailed,                  ///< numerical failure (see message)
};
inline constexpr EnumName<SearchStatus> kSearchStatusNames[] = {
    {SearchStatus::kFeasible, "feasible"},
    {SearchStatus::kInfeasible, "infeasible"},
    {SearchStatus::kRejectedByVerification, "rejected_by_verification"},
    {SearchStatus::kLimitReached, "limit_reached"},
    {SearchStatus::kFailed, "failed"}};
inline const char* ToString(SearchStatus status) { return NameOf(kSearchStatusNames, status); }

/// A placement that makes a grasp task-feasible: θ (empty for pose lists), x_f, g_f and the
/// clearance estimate at g_f. placement_index is −1 when a continuous solver found θ.
struct Witness {
  int placement_index = 0;
  Eigen::VectorXd theta;
  Eigen::Isometry3d X_WOf, X_WGf;
  double place_clearance = 0;
  /// The least clearance bound along the place leg and the retreat (NaN: motions not checked).
  double place_leg_clearance = std::numeric_limits<double>::quiet_NaN();
  double retreat_clearance = std::numeric_limits<double>::quiet_NaN();
  /// The object's clearance bounds at x_f and along the place leg (NaN: not checked).
  double object_clearance = std::numeric_limits<double>::quiet_NaN();
  double object_leg_clearance = std::numeric_limits<double>::quiet_NaN();
};

/// What a search tells about one grasp (Eq. 1d, 1e): the status and, when feasible, the
/// witness; θ is the witness's, or the best point a continuous backend saw (empty when none).
struct [[nodiscard]] SearchOutcome {
  SearchStatus status = SearchStatus::kFailed;
  std::string message;
  std::optional<Witness> witness;
  Eigen::VectorXd theta;
  double clearance = std::numeric_limits<double>::quiet_NaN();  ///< verified, at θ
  long placements_checked = 0;    ///< samples decided, or a backend's iterations
  long feasible_placements = -1;  ///< counted only when a search checks every sample
  int iterations = 0;
  long sdf_queries = 0;
  /// Placements clear at g_f that are no witness: their place leg, or (leg clear) their
  /// retreat, is blocked.
  long blocked_legs = 0, blocked_retreats = 0;
  double seconds = 0;  ///< set by FilterGrasps
  /// What a certifying search (branch and bound) proved: feasible, infeasible_certified or
  /// undecided_below_resolution; empty for searches that certify nothing.
  std::string certificate;
  bool feasible() const { return status == SearchStatus::kFeasible; }
};

/// A grasp that cleared the pick check (Eq. 1c), as a search sees it: g0, x0, the checker that
/// decides clearance and the gripper it prepared at the grasp's width; with motion checks, the
/// checker of the place leg and retreat and the gripper open for the retreat.
struct PickedGrasp {
  const Grasp& grasp;
  const Eigen::Isometry3d& X_WO0;
  const ClearanceChecker& checker;
  const PreparedGripper& gripper;
  const MotionChecker* motions = nullptr;  ///< null: the paper's two-pose check
  const PreparedGripper* released = nullptr;
};

/// Whether a placement whose g_f cleared is a witness: its place leg and then its retreat
/// certified clear (always, without motion checks). Counts a blocked one into `outcome` and, for
/// a witness, fills its segment clearances.
bool MotionsClear(const PickedGrasp& grasp, Witness* witness, SearchOutcome* outcome);

/// One interface for every way of finding x_f ∈ S_f with a clear g_f (DESIGN §7): the paper's
/// discrete search (core/placement/discrete_search.h) and the continuous backends
/// (solvers/). FilterGrasps (core/filter) runs it on every grasp; the registry
/// (solvers/placement_methods.h) maps method names to searches.
class PlacementSearch {
 public:
  virtual ~PlacementSearch() = default;
  virtual std::string name() const = 0;
  /// False when a backend's library was not built; unavailable_reason() says what to install.
  virtual bool available() const { return true; }
  virtual std::string unavailable_reason() const { return {}; }
  /// False when searches must not run concurrently (Ipopt's MUMPS): grasps are then decided
  /// one after another, so per-grasp times do not include waiting.
  virtual bool thread_safe() const { return true; }
  /// Searches S_f for the grasp; never claims feasible without a verified witness.
  virtual SearchOutcome Search(const PickedGrasp& grasp) const = 0;
};

}  // namespace placegrasp
