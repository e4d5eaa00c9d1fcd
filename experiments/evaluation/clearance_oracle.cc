#include "experiments/evaluation/clearance_oracle.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "core/grasps/antipodal_check.h"
#include "core/grasps/held_grasp.h"
#include "core/placement/straight_motion.h"
#include "experiments/fixtures/pose_error.h"

namespace placegrasp {
void OracleOptions::Validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("oracle ") + name + " must be positive");
    }
  };
  if (!(refinement >= 1) || !std::isfinite(refinement)) {
    throw std::invalid_argument("oracle refinement must be 1 or more");
  }
  positive(motion_step, "motion_step");
  positive(pregrasp_distance, "pregrasp_distance");
  positive(friction, "friction");
}

ClearanceOracle::ClearanceOracle(const TaskScenario& scenario, const OracleOptions& options)
    : scenario_(scenario),
      options_(options),
      environment_(scenario.scene.environment),
      object_(scenario.scene.object.mesh_O, "the " + scenario.task + " object mesh"),
      gripper_(scenario.scene.gripper, 0.004) {
  options_.Validate();
  const PlacingSet truth = ScenarioPlacingSet(scenario, PlacingSetKind::kProduct);
  placements_ = truth.Sample(
      {scenario.rotation.step / options_.refinement, scenario.linear.step / options_.refinement});
  object_fits_.reset(new std::atomic<signed char>[placements_.size()]);
  for (size_t i = 0; i < placements_.size(); ++i) object_fits_[i] = 0;
}

ClearanceOracle::~ClearanceOracle() = default;

PickTruth ClearanceOracle::Pick(const Grasp& grasp) const {
  AntipodalCheckOptions antipodal;
  antipodal.friction = options_.friction;
  const HeldGrasp held(scenario_.scene.object.X_WO0, grasp.X_WG);
  const AntipodalCheckResult contact =
      CheckAntipodal(object_.solid(), gripper_, held.X_OG(), grasp.width, antipodal);
  if (!contact.ok) return {false, contact.reason};
  if (environment_.GripperCollides(gripper_, grasp.width, grasp.X_WG)) {
    return {false, "collision_at_g0"};
  }
  const Eigen::Vector3d back = -grasp.X_WG.linear().col(2);  // the approach runs along +z_G
  const bool free =
      StraightMotionKeeps(options_.pregrasp_distance, options_.motion_step, 0, [&](double s) {
        return environment_.Distance(gripper_, grasp.width,
                                     Eigen::Translation3d(s * back) * grasp.X_WG);
      });
  return free ? PickTruth{true, "ok"} : PickTruth{false, "collision_on_approach"};
}

bool ClearanceOracle::ObjectFitsAt(const Eigen::Isometry3d& X_WOf) const {
  const Eigen::Vector3d back = -scenario_.approach_W;
  return StraightMotionKeeps(scenario_.approach_distance, options_.motion_step, 0, [&](double s) {
    return environment_.BodyDistance(object_, Eigen::Translation3d(s * back) * X_WOf);
  });
}

bool ClearanceOracle::ObjectFits(int index) const {
  signed char known = object_fits_[index].load(std::memory_order_relaxed);
  if (known == 0) {
    known = ObjectFitsAt(placements_[index].X_WOf) ? 1 : 2;
    object_fits_[index].store(known, std::memory_order_relaxed);
  }
  return known == 1;
}

bool ClearanceOracle::GripperApproachFree(const Grasp& grasp,
                                          const Eigen::Isometry3d& X_WGf) const {
  const Eigen::Vector3d back = -scenario_.approach_W;
  return StraightMotionKeeps(scenario_.approach_distance, options_.motion_step, 0, [&](double s) {
    return environment_.Distance(gripper_, grasp.width, Eigen::Translation3d(s * back) * X_WGf);
  });
}

bool ClearanceOracle::Achieves(const Grasp& grasp, const Eigen::Isometry3d& X_WGf,
                               int placement) const {
  return !environment_.GripperCollides(gripper_, grasp.width, X_WGf) && ObjectFits(placement) &&
         GripperApproachFree(grasp, X_WGf);
}

PlaceTruth ClearanceOracle::Place(const Grasp& grasp) const {
  PlaceTruth truth;
  const HeldGrasp held(scenario_.scene.object.X_WO0, grasp.X_WG);
  for (size_t i = 0; i < placements_.size(); ++i) {
    ++truth.checked;
    if (!Achieves(grasp, held.GripperAt(placements_[i].X_WOf), static_cast<int>(i))) continue;
    truth.achievable = true;
    truth.placement = static_cast<int>(i);
    return truth;
  }
  return truth;
}

std::vector<int> ClearanceOracle::AchievingPlacements(const Grasp& grasp, int count) const {
  const size_t n = placements_.size();
  if (count < 1 || n == 0) return {};
  size_t stride = std::max<size_t>(1, static_cast<size_t>(0.618 * n));
  while (std::gcd(stride, n) != 1) ++stride;
  const HeldGrasp held(scenario_.scene.object.X_WO0, grasp.X_WG);
  std::vector<std::pair<double, int>> found;  // (−clearance, index)
  for (size_t k = 0, i = 0; k < n && found.size() < 4 * static_cast<size_t>(count);
       ++k, i = (i + stride) % n) {
    const Eigen::Isometry3d X_WGf = held.GripperAt(placements_[i].X_WOf);
    if (!Achieves(grasp, X_WGf, static_cast<int>(i))) continue;
    found.emplace_back(-environment_.Distance(gripper_, grasp.width, X_WGf), static_cast<int>(i));
  }
  std::sort(found.begin(), found.end());
  std::vector<int> best;
  for (size_t k = 0; k < found.size() && static_cast<int>(k) < count; ++k) {
    best.push_back(found[k].second);
  }
  return best;
}

int ClearanceOracle::NoiseSuccesses(const PlaceTruth& truth, double sigma_translation,
                                    double sigma_rotation, int draws, std::uint64_t seed) const {
  if (!truth.achievable) return 0;
  std::mt19937_64 engine(seed);
  const PoseError error{sigma_translation, sigma_rotation};
  int successes = 0;
  for (int n = 0; n < draws; ++n) {
    successes += ObjectFitsAt(placements_[truth.placement].X_WOf * error.Draw(engine));
  }
  return successes;
}

}  // namespace placegrasp
