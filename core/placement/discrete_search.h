#pragma once

#include <vector>

#include "core/placement/object_clearance.h"
#include "core/placement/placement_search.h"
#include "core/placement/placing_set.h"

namespace placegrasp {

/// Most gripper poses an all-placements run may check (grasps × placements): at about a
/// microsecond each on 2 cores, the cap is minutes, not days.
inline constexpr double kMaxFullMapPoses = 1e8;

/// @throws InvalidField("all_placements", ...) when grasps × placements exceeds
/// kMaxFullMapPoses.
void CheckFullMapSize(size_t grasps, size_t placements);

/// The paper's search: the placements of a sampled S_f in order until one clears (Eq. 1d) —
/// exists semantics — or, with `all_placements`, every one of them, counting the feasible and
/// keeping the one with the largest clearance as the witness. With `object` (the object's
/// verdict on each placement, object_clearance.h), placements where the object is blocked are
/// skipped.
class DiscreteSearch final : public PlacementSearch {
 public:
  /// @throws std::invalid_argument when `object` is neither empty nor one per placement.
  explicit DiscreteSearch(std::vector<Placement> placements, bool all_placements = false,
                          std::vector<ObjectClearance> object = {});
  std::string name() const override { return "discrete"; }
  SearchOutcome Search(const PickedGrasp& grasp) const override;
  const std::vector<Placement>& placements() const { return placements_; }

 private:
  std::vector<Placement> placements_;
  bool all_placements_;
  std::vector<ObjectClearance> object_;
  long object_blocked_ = 0;
};

}  // namespace placegrasp
