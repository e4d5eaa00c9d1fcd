#pragma once

#include <vector>

#include "core/grasps/grasp.h"
#include "core/placement/clearance.h"
#include "core/placement/placement_search.h"
#include "core/util/enum_names.h"
#include "core/util/progress_bar.h"

namespace placegrasp {

/// Why a grasp was kept or rejected (the result file's `reason`), in the order the checks run.
/// With motion checks, a grasp none of whose placements is a witness is rejected for the
/// furthest motion some placement clear at g_f reached: its retreat, else its place leg.
enum class GraspVerdict {
  kOk,
  kPickCollision,
  kApproachCollision,
  kLiftCollision,
  kNoFeasiblePlacement,
  kPlaceLegCollision,
  kRetreatCollision
};
inline constexpr EnumName<GraspVerdict> kGraspVerdictNames[] = {
    {GraspVerdict::kOk, "ok"},
    {GraspVerdict::kPickCollision, "pick_collision"},
    {GraspVerdict::kApproachCollision, "approach_collision"},
    {GraspVerdict::kLiftCollision, "lift_collision"},
    {GraspVerdict::kNoFeasiblePlacement, "no_feasible_placement"},
    {GraspVerdict::kPlaceLegCollision, "place_leg_collision"},
    {GraspVerdict::kRetreatCollision, "retreat_collision"}};
inline const char* ToString(GraspVerdict verdict) { return NameOf(kGraspVerdictNames, verdict); }

/// One grasp decided: the pick clearance (Eq. 1c), with motion checks the approach and the lift,
/// and, when they clear, the search's outcome.
struct GraspDecision {
  GraspVerdict verdict = GraspVerdict::kPickCollision;
  double pick_clearance = 0;
  long pick_queries = 0;                           ///< at g0, along the approach and the lift
  std::optional<SegmentClearance> approach, lift;  ///< checked, in this order, after the pick
  bool searched = false;  ///< false after a pick, approach or lift collision: `search` is empty
  SearchOutcome search;
  bool feasible() const { return verdict == GraspVerdict::kOk; }
  const std::optional<Witness>& witness() const { return search.witness; }
  long sdf_queries() const { return pick_queries + search.sdf_queries; }
};

struct FilterResult {
  std::vector<GraspDecision> decisions;  ///< one per grasp, in input order
  int selected = -1;                     ///< index of the max-quality feasible grasp, or −1
  double seconds = 0;
  /// How many decisions have each verdict, indexed by the verdict's value.
  std::vector<long> VerdictCounts() const;
};

/// The paper's method (Eq. 1a–1e) with any placement search: for each grasp the pick
/// clearance (1c); when it clears, `search` looks for x_f ∈ S_f (1e) with g_f = x_f·x0⁻¹·g0
/// (1b) clear (1d). Then the max-quality feasible grasp is selected (1a). With `motions`, a
/// grasp also needs its approach and lift clear, and a witness its place leg and retreat
/// (grasp_motions.h); without, the decisions are the paper's two-pose ones. In parallel over
/// grasps (one after another for a search that is not thread_safe()); `progress` (optional) is
/// advanced once per grasp.
/// @throws std::invalid_argument when the search is not available (saying what to install).
FilterResult FilterGrasps(const std::vector<Grasp>& grasps, const Eigen::Isometry3d& X_WO0,
                          const ClearanceChecker& checker, const PlacementSearch& search,
                          const MotionChecker* motions = nullptr, ProgressBar* progress = nullptr);

/// Eq. 1c alone (the paper's Vanilla: "only considering the picking condition"): the pick
/// clearance at g0 and, with `motions`, the approach and the lift. The verdict is kOk when they
/// clear; nothing is searched.
GraspDecision DecidePick(const Grasp& grasp, const ClearanceChecker& checker,
                         const MotionChecker* motions = nullptr);

/// Eq. 1a: the index of the feasible grasp of largest quality, ties to the lower index; −1 when
/// none is feasible.
int SelectMaxQuality(const std::vector<Grasp>& grasps, const std::vector<GraspDecision>& decisions);

}  // namespace placegrasp
