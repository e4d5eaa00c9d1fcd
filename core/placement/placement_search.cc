#include "core/placement/placement_search.h"

namespace placegrasp {

bool MotionsClear(const PickedGrasp& grasp, Witness* witness, SearchOutcome* outcome) {
  if (!grasp.motions) return true;
  const SegmentClearance leg = grasp.motions->PlaceLeg(grasp.gripper, witness->X_WGf);
  outcome->sdf_queries += leg.queries;
  if (!leg.clear) {
    ++outcome->blocked_legs;
    return false;
  }
  const SegmentClearance retreat = grasp.motions->Retreat(*grasp.released, witness->X_WGf);
  outcome->sdf_queries += retreat.queries;
  if (!retreat.clear) {
    ++outcome->blocked_retreats;
    return false;
  }
  witness->place_leg_clearance = leg.clearance;
  witness->retreat_clearance = retreat.clearance;
  return true;
}

}  // namespace placegrasp
