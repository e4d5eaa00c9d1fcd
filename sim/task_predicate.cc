#include "sim/task_predicate.h"

#include <algorithm>
#include <cmath>

#include "sim/sentence.h"

namespace placegrasp {
namespace {

// Resting on the region's floor, a piece's corner may sink a fraction of a millimetre into it.
constexpr double kRegionTolerance = 0.001;
constexpr double kRestSpeed = 0.02;        // [m/s]
constexpr double kRestAngularSpeed = 0.2;  // [rad/s]

bool Supports(const TaskSpec& task, const Scene& scene, int part) {
  return std::find(task.support.begin(), task.support.end(), scene.environment[part].name) !=
         task.support.end();
}

TaskVerdict Hanging(const TaskSpec& task, const Scene& scene, const PhysicsState& state) {
  const Eigen::Vector3d centre = state.ObjectCentreOfMass();
  bool borne = false;
  double highest = -INFINITY;
  for (const PhysicsState::Contact& c : state.Contacts()) {
    if (!c.Involves(GeomRole::Kind::kObject)) continue;
    const int part = c.EnvironmentPart();
    if (!Supports(task, scene, part)) {
      return {false, "fell: rests on " + scene.environment[part].name};
    }
    borne = true;
    highest = std::max(highest, c.point.z() - centre.z());
  }
  if (!borne) return {false, "fell: touches no support"};
  if (highest <= 0) {
    return {false, Sentence("not hanging: every support contact is below the centre of mass, "
                            "the highest by %.1f mm",
                            -1e3 * highest)};
  }
  return {true, "ok"};
}

TaskVerdict Placing(const TaskSpec& task, const PhysicsModel& model, const PhysicsState& state) {
  const Eigen::Isometry3d X_RO = task.region_pose.inverse() * state.ObjectPose();
  const Eigen::Vector3d half = 0.5 * task.region_size;
  double outside = 0;
  for (const BoxPiece& box : model.object_pieces()) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      const Eigen::Vector3d p = X_RO * (box.centre + 0.5 * box.size.cwiseProduct(sign));
      outside = std::max(outside, (p.cwiseAbs() - half).maxCoeff());
    }
  }
  if (outside > kRegionTolerance) {
    return {false,
            Sentence("outside the region: a point of the object %.1f mm beyond it", 1e3 * outside)};
  }
  return {true, "ok"};
}

TaskVerdict Insertion(const TaskSpec& task, const Scene& scene, const PhysicsState& state) {
  const Eigen::Isometry3d X_WO = state.ObjectPose();
  const Eigen::Vector3d tip = X_WO.translation() - task.entry;
  const double depth = tip.dot(task.axis);
  const double lateral = (tip - depth * task.axis).norm();
  const double tilt = std::acos(std::clamp(
      (X_WO.linear() * scene.object.insertion_axis_O).normalized().dot(task.axis), -1.0, 1.0));
  if (depth < task.depth) {
    return {false, Sentence("not inserted: the tip %.1f mm past the entry of %.1f mm required",
                            1e3 * depth, 1e3 * task.depth)};
  }
  if (lateral > task.tolerance) {
    return {false, Sentence("not inserted: the tip %.1f mm off the axis (tolerance %.1f mm)",
                            1e3 * lateral, 1e3 * task.tolerance)};
  }
  if (tilt > 10 * M_PI / 180) {
    return {false, Sentence("not inserted: tilted %.1f deg from the axis", tilt * 180 / M_PI)};
  }
  return {true, "ok"};
}

}  // namespace

bool AtRest(const PhysicsState& state) {
  return state.ObjectSpeed() <= kRestSpeed && state.ObjectAngularSpeed() <= kRestAngularSpeed;
}

TaskVerdict JudgeTask(const TaskSpec& task, const Scene& scene, const PhysicsModel& model,
                      const PhysicsState& state) {
  for (const PhysicsState::Contact& c : state.Contacts()) {
    if (c.Involves(GeomRole::Kind::kObject) && c.InvolvesGripper()) {
      return {false, "still touches the gripper"};
    }
  }
  if (!AtRest(state)) {
    return {false, Sentence("not at rest: still moving at %.3f m/s, %.2f rad/s",
                            state.ObjectSpeed(), state.ObjectAngularSpeed())};
  }
  switch (task.type) {
    case TaskSpec::Type::kHanging:
      return Hanging(task, scene, state);
    case TaskSpec::Type::kPlacing:
      return Placing(task, model, state);
    case TaskSpec::Type::kInsertion:
      return Insertion(task, scene, state);
  }
  return {false, "unknown task"};
}

}  // namespace placegrasp
