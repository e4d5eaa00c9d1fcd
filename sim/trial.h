#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/grasps/grasp.h"
#include "core/scene/scene.h"
#include "sim/physics_model.h"

namespace placegrasp {

/// The stages of a trial, in order (DESIGN §9): the hand appears at the pregrasp (back along
/// −z_G by motion.approach from g0, fingers at the grasp's width), approaches g0, closes, lifts
/// by motion.lift, is carried up and over and down to the pre-place pose (transfer: back along
/// motion.place_direction by motion.place_leg from g_f; the environment is out of the transfer's
/// physics, as a motion planner would route it, and the pre-place pose must be clear of it),
/// places along the leg into g_f, opens,
/// retreats along −z_G by motion.retreat, and the object settles on its own.
enum class TrialStage {
  kPregrasp,
  kApproach,
  kClose,
  kLift,
  kTransfer,
  kPrePlace,
  kPlace,
  kOpen,
  kRetreat,
  kSettle,
  kDone
};
inline constexpr EnumName<TrialStage> kTrialStageNames[] = {
    {TrialStage::kPregrasp, "pregrasp"}, {TrialStage::kApproach, "approach"},
    {TrialStage::kClose, "close"},       {TrialStage::kLift, "lift"},
    {TrialStage::kTransfer, "transfer"}, {TrialStage::kPrePlace, "pre-place"},
    {TrialStage::kPlace, "place"},       {TrialStage::kOpen, "open"},
    {TrialStage::kRetreat, "retreat"},   {TrialStage::kSettle, "settle"},
    {TrialStage::kDone, "done"}};
inline const char* ToString(TrialStage stage) { return NameOf(kTrialStageNames, stage); }

/// The state of the trial every `kKeyframeInterval` seconds, for the replay page.
struct TrialKeyframe {
  double time = 0;
  TrialStage stage = TrialStage::kPregrasp;
  Eigen::Isometry3d X_WO, X_WG;
  double width = 0;
};
inline constexpr double kKeyframeInterval = 0.02;

struct TrialOutcome {
  int grasp = -1;
  bool success = false;
  TrialStage stage = TrialStage::kDone;  ///< the first failed stage, or done
  std::string reason;                    ///< "ok" or why the stage failed
  Eigen::Isometry3d X_WO_final = Eigen::Isometry3d::Identity();
  double position_error = 0, rotation_error = 0;  ///< of X_WO_final from x_f [m], [rad]
  double sim_time = 0;                            ///< simulated [s]
  std::vector<TrialKeyframe> keyframes;           ///< when recorded
};

/// Executes grasp g0 and the placement x_f on `state` (of a model built from `scene`, the
/// truth), with the scene's task and motion; the state is reset first, so one state serves
/// trial after trial. Deterministic: the same inputs give the same outcome.
/// @throws std::invalid_argument when the scene states no `task:` (saying what to add), or the
/// grasp's width is outside the gripper's opening.
TrialOutcome RunTrial(const Scene& scene, PhysicsState& state, const Grasp& grasp,
                      const Eigen::Isometry3d& X_WOf, bool record_keyframes = false);
/// The same on a fresh state of `model`.
TrialOutcome RunTrial(const Scene& scene, const PhysicsModel& model, const Grasp& grasp,
                      const Eigen::Isometry3d& X_WOf, bool record_keyframes = false);

/// The sentence a trial on a scene without `task:` is refused with.
void RequireTask(const Scene& scene);

}  // namespace placegrasp
