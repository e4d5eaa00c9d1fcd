#include "sim/trial.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

#include "core/grasps/held_grasp.h"
#include "core/placement/grasp_motions.h"
#include "sim/sentence.h"
#include "sim/task_predicate.h"

namespace placegrasp {
namespace {

constexpr double kSlip = 0.01;            // in-hand slide that counts as a slip [m]
constexpr double kSlipAngle = 0.2;        // [rad]
constexpr double kPushed = 0.005;         // object moved by the approach [m]
constexpr double kCloseTime = 1.0;        // at most [s]
constexpr double kOpenTime = 0.5;         // at most [s]
constexpr double kSteadyTime = 0.05;      // the fingers have stopped when their opening
constexpr double kSteadyWidth = 0.00002;  // changes less than this over that time [s], [m]
constexpr double kFullSqueeze = 0.99;     // of the grasp force
constexpr double kRestTime = 0.3;         // settled: at rest this long [s]
constexpr double kCaught = 0.5;  // caught: the object's motion within this much of the retreat's
constexpr double kTransferHeight = 0.08;  // the transfer's rise above both ends [m]
constexpr double kBlocked = 0.001;        // stopped this far short of x_f on the leg [m]

double Angle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

Eigen::Isometry3d Shifted(const Eigen::Isometry3d& X, const Eigen::Vector3d& t_W) {
  Eigen::Isometry3d out = X;
  out.translation() += t_W;
  return out;
}

// Position and orientation interpolated with a smooth start and stop (s = 3u² − 2u³), so the
// held object feels no jerk.
Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double u) {
  const double s = u * u * (3 - 2 * u);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1 - s) * a.translation() + s * b.translation();
  out.linear() =
      Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

class Trial {
 public:
  Trial(const Scene& scene, PhysicsState& state, bool record)
      : scene_(scene), state_(state), record_(record) {}

  const std::optional<std::string>& failure() const { return failure_; }
  TrialStage stage() const { return stage_; }
  std::vector<TrialKeyframe>& keyframes() { return keyframes_; }

  void Begin(TrialStage stage) { stage_ = stage; }
  void Fail(const std::string& reason) {
    if (!failure_) failure_ = reason;
  }

  // What the stage forbids, checked after every step.
  struct Watch {
    bool hand_environment = true;           // the gripper touching the environment
    bool object_environment = false;        // the held object touching the environment
    std::optional<Eigen::Isometry3d> X_GO;  // the object's pose in the hand, while held
    std::optional<Eigen::Isometry3d> X_WO;  // the object's pose, while it must stay put
  };

  // Drives the hand's target from `from` to `to` in `duration` seconds at fingers `width`.
  void Move(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double duration,
            double width, const Watch& watch) {
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / timestep())));
    for (int i = 1; i <= steps && !failure_; ++i) {
      StepAndCheck(Interpolate(from, to, double(i) / steps), width, watch);
    }
  }
  void Hold(const Eigen::Isometry3d& at, double duration, double width, const Watch& watch) {
    Move(at, at, duration, width, watch);
  }
  // Holds for at most `duration` seconds, ending early after the step at which `done()` holds.
  template <typename Done>
  void HoldUntil(const Eigen::Isometry3d& at, double duration, double width, const Watch& watch,
                 Done done) {
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / timestep())));
    for (int i = 1; i <= steps && !failure_; ++i) {
      StepAndCheck(at, width, watch);
      if (done()) break;
    }
  }

  void StepAndCheck(const Eigen::Isometry3d& target, double width, const Watch& watch) {
    try {
      state_.Step(target, width);
    } catch (const std::runtime_error& e) {  // the next Reset starts the state afresh
      return Fail(std::string("physics error: ") + e.what());
    }
    Record();
    Check(watch);
  }

  void Check(const Watch& watch) {
    for (const PhysicsState::Contact& c : state_.Contacts()) {
      const int part = c.EnvironmentPart();
      if (part < 0) continue;
      const std::string name = scene_.environment[part].name;
      if (watch.hand_environment && c.InvolvesGripper()) return Fail("the gripper hits " + name);
      if (watch.object_environment && c.Involves(GeomRole::Kind::kObject)) {
        return Fail("the object hits " + name);
      }
    }
    if (watch.X_GO) {
      // The slide is measured where the fingers hold it: how far the TCP moved over the object's
      // surface (the object's origin swings far on a small turn about the pinch, which the
      // angle bounds on its own).
      const Eigen::Isometry3d X_GO = ObjectInHand();
      const double slide =
          (X_GO.inverse().translation() - watch.X_GO->inverse().translation()).norm();
      const double turn = Angle(watch.X_GO->linear().transpose() * X_GO.linear());
      if (slide > kSlip || turn > kSlipAngle) {
        return Fail(Sentence("slip: the object slid %.1f mm and turned %.2f rad in the hand",
                             1e3 * slide, turn));
      }
    }
    if (watch.X_WO) {
      const Eigen::Isometry3d moved = watch.X_WO->inverse() * state_.ObjectPose();
      if (moved.translation().norm() > kPushed || Angle(moved.linear()) > kSlipAngle) {
        return Fail(Sentence("the gripper pushed the object %.1f mm, %.2f rad",
                             1e3 * moved.translation().norm(), Angle(moved.linear())));
      }
    }
  }

  Eigen::Isometry3d ObjectInHand() const {
    return state_.HandPose().inverse() * state_.ObjectPose();
  }
  double timestep() const { return state_.model().settings().timestep; }

 private:
  void Record() {
    if (!record_ || state_.time() + 1e-9 < next_keyframe_) return;
    next_keyframe_ = state_.time() + kKeyframeInterval;
    keyframes_.push_back(
        {state_.time(), stage_, state_.ObjectPose(), state_.HandPose(), state_.FingerWidth()});
  }

  const Scene& scene_;
  PhysicsState& state_;
  bool record_;
  double next_keyframe_ = 0;
  TrialStage stage_ = TrialStage::kPregrasp;
  std::optional<std::string> failure_;
  std::vector<TrialKeyframe> keyframes_;
};

}  // namespace

void RequireTask(const Scene& scene) {
  if (!scene.task) {
    throw std::invalid_argument(
        (scene.path.empty() ? std::string("the scene") : scene.path) +
        " states no task, so a trial has nothing to judge; add `task: {type: hanging, support: "
        "PART}`, `{type: placing, region: {size, pose}}` or `{type: insertion, entry, axis, "
        "depth, tolerance}` (README \"Scene file\")");
  }
}

TrialOutcome RunTrial(const Scene& scene, const PhysicsModel& model, const Grasp& grasp,
                      const Eigen::Isometry3d& X_WOf, bool record_keyframes) {
  PhysicsState state(model);
  return RunTrial(scene, state, grasp, X_WOf, record_keyframes);
}

TrialOutcome RunTrial(const Scene& scene, PhysicsState& state, const Grasp& grasp,
                      const Eigen::Isometry3d& X_WOf, bool record_keyframes) {
  RequireTask(scene);
  CheckGraspWidth(grasp.width, scene.gripper.max_opening);
  const PhysicsModel& model = state.model();
  const PhysicsSettings& settings = model.settings();
  const MotionSettings& motion = scene.motion;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Isometry3d& g0 = grasp.X_WG;
  const Eigen::Isometry3d gf = GripperAtPlacement(X_WOf, scene.object.X_WO0, g0);
  const GraspMotions motions = MotionsOf(g0, gf, motion);  // the filter's own segments
  const Eigen::Isometry3d pregrasp = motions.approach.start;
  const Eigen::Isometry3d lifted = motions.lift.At(1);
  const Eigen::Isometry3d preplace = motions.place_leg.start;
  const double top =
      std::max(lifted.translation().z(), preplace.translation().z()) + kTransferHeight;
  const Eigen::Isometry3d raised = Shifted(lifted, (top - lifted.translation().z()) * up);
  const Eigen::Isometry3d over = Shifted(preplace, (top - preplace.translation().z()) * up);
  const double width = grasp.width;
  const auto travel = [&](double distance, double speed) {
    return std::max(0.1, distance / speed);
  };

  Trial trial(scene, state, record_keyframes);
  state.Reset(scene.object.X_WO0, pregrasp, width);
  using Watch = Trial::Watch;

  // Pregrasp: the hand appears there; it must be clear.
  trial.Begin(TrialStage::kPregrasp);
  trial.Check(Watch{});
  // Approach: along +z_G into g0; the object must stay where it stands.
  if (!trial.failure()) {
    trial.Begin(TrialStage::kApproach);
    Watch watch;
    watch.X_WO = scene.object.X_WO0;
    trial.Move(pregrasp, g0, travel(motion.approach, settings.hand_speed), width, watch);
  }
  // Close: the fingers squeeze until they stop on the object (their opening steady over
  // kSteadyTime) and squeeze with the full force, for at most kCloseTime.
  Eigen::Isometry3d X_GO = Eigen::Isometry3d::Identity();
  if (!trial.failure()) {
    trial.Begin(TrialStage::kClose);
    const double start = state.time();
    std::deque<double> widths;  // over the last kSteadyTime
    trial.HoldUntil(g0, kCloseTime, 0.0, Watch{}, [&] {
      widths.push_back(state.FingerWidth());
      if (state.time() - start < kSteadyTime || widths.size() < 2) return false;
      widths.pop_front();
      return std::abs(widths.back() - widths.front()) < kSteadyWidth &&
             state.SqueezeForce() >= kFullSqueeze * settings.grasp_force;
    });
    if (!trial.failure() && state.FingerWidth() < 0.0005)
      trial.Fail("missed: the fingers closed on nothing");
    X_GO = trial.ObjectInHand();
  }
  const auto held = [&](bool object_environment) {
    Watch watch;
    watch.X_GO = X_GO;
    watch.object_environment = object_environment;
    return watch;
  };
  if (!trial.failure()) {
    trial.Begin(TrialStage::kLift);
    trial.Move(g0, lifted, travel(motion.lift, settings.hand_speed), 0.0, held(false));
  }
  if (!trial.failure()) {
    trial.Begin(TrialStage::kTransfer);
    // Up, across and down to the pre-place pose without the environment: a robot's motion
    // planner routes the transfer, which neither the method nor the trial decides. The held
    // object still feels the motion.
    state.SetEnvironmentCollisions(false);
    const double rise = top - lifted.translation().z();
    trial.Move(lifted, raised, travel(rise, settings.transfer_speed), 0.0, held(false));
    const double across = (over.translation() - raised.translation()).norm();
    const double turn = Angle(raised.linear().transpose() * over.linear());
    trial.Move(raised, over,
               std::max(travel(across, settings.transfer_speed), turn / settings.turn_speed), 0.0,
               held(false));
    const double down = top - preplace.translation().z();
    trial.Move(over, preplace, travel(down, settings.transfer_speed), 0.0, held(false));
  }
  // Pre-place: the environment back; the gripper and the object must be clear of it there.
  if (!trial.failure()) {
    trial.Begin(TrialStage::kPrePlace);
    state.SetEnvironmentCollisions(true);
    trial.Hold(preplace, 0.1, 0.0, held(true));
  }
  // Place: along the leg into g_f, the object may touch its support. Insertion comes with a
  // compliant wrist that stops pushing at its force limit; a plug still short of x_f along the
  // leg then is jammed, whatever it might do once let go (a connector does not fall in).
  if (!trial.failure()) {
    trial.Begin(TrialStage::kPlace);
    const bool compliant = scene.task->type == TaskSpec::Type::kInsertion;
    if (compliant) state.SetCompliantWrist(true);
    const double speed = compliant ? settings.insertion_speed : settings.hand_speed;
    const int steps = std::max(
        1, static_cast<int>(std::ceil(travel(motion.place_leg, speed) / settings.timestep)));
    double u = 0;
    bool stalled = false;
    Watch watch;
    for (int i = 1; i <= steps && !trial.failure(); ++i) {
      const double next = double(i) / steps;
      const Eigen::Isometry3d target = Interpolate(preplace, gf, next);
      const double lag =
          (target.translation() - state.HandPose().translation()).dot(motion.place_direction);
      if (compliant && lag > settings.push_limit) {
        stalled = true;  // the force limit: hold the target where it is
      } else {
        u = next;
      }
      trial.StepAndCheck(Interpolate(preplace, gf, u), 0.0, watch);
    }
    trial.Hold(Interpolate(preplace, gf, u), 0.2, 0.0, watch);
    const double short_of =
        (X_WOf.translation() - state.ObjectPose().translation()).dot(motion.place_direction);
    if (compliant && !trial.failure() && short_of > kBlocked) {
      trial.Fail(
          Sentence("jammed: the object stopped %.1f mm short along the leg", 1e3 * short_of) +
          (stalled ? "; the wrist reached its force limit" : ""));
    }
  }
  // Open by motion.release (within the stroke), so the fingers let go cleanly.
  const double release = ReleaseWidth(width, scene.gripper.max_opening, motion);
  if (!trial.failure()) {
    trial.Begin(TrialStage::kOpen);
    trial.HoldUntil(state.HandPose(), kOpenTime, release, Watch{},
                    [&] { return state.FingerWidth() >= release - kSteadyWidth; });
  }
  if (!trial.failure()) {
    trial.Begin(TrialStage::kRetreat);
    state.SetCompliantWrist(false);
    const Eigen::Isometry3d from = state.HandPose();
    const Eigen::Isometry3d away = Shifted(from, -motion.retreat * from.linear().col(2));
    const Eigen::Isometry3d object_before = state.ObjectPose();
    trial.Move(from, away, travel(motion.retreat, settings.hand_speed), release, Watch{});
    // Caught: the object went along with the hand (not merely touching a finger as it falls).
    const Eigen::Vector3d lag = (state.ObjectPose().translation() - object_before.translation()) -
                                (state.HandPose().translation() - from.translation());
    if (!trial.failure() && lag.norm() < kCaught * motion.retreat) {
      trial.Fail(
          Sentence("the object stays caught in the open gripper: it followed the hand "
                   "back to within %.0f mm",
                   1e3 * lag.norm()));
    }
    if (!trial.failure()) {
      trial.Begin(TrialStage::kSettle);
      // Until the object has been at rest for kRestTime, for at most settle_time.
      double rest_since = state.time();
      trial.HoldUntil(away, settings.settle_time, release, Watch{}, [&] {
        if (!AtRest(state)) rest_since = state.time();
        return state.time() - rest_since >= kRestTime;
      });
    }
  }

  TrialOutcome outcome;
  outcome.grasp = grasp.id;
  if (trial.failure()) {
    outcome.stage = trial.stage();
    outcome.reason = *trial.failure();
  } else {
    const TaskVerdict verdict = JudgeTask(*scene.task, scene, model, state);
    outcome.success = verdict.success;
    outcome.stage = verdict.success ? TrialStage::kDone : TrialStage::kSettle;
    outcome.reason = verdict.reason;
  }
  outcome.X_WO_final = state.ObjectPose();
  outcome.position_error = (outcome.X_WO_final.translation() - X_WOf.translation()).norm();
  outcome.rotation_error = Angle(X_WOf.linear().transpose() * outcome.X_WO_final.linear());
  outcome.sim_time = state.time();
  outcome.keyframes = std::move(trial.keyframes());
  return outcome;
}

}  // namespace placegrasp
