#include "core/task_filter.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/wall_clock.h"

namespace placegrasp {
namespace {

void RequirePositive(const std::optional<double>& value, const char* name) {
  if (value && (!(*value > 0) || !std::isfinite(*value))) {
    throw std::invalid_argument(std::string(name) + " must be positive, got " +
                                std::to_string(*value));
  }
}

}  // namespace

void TaskFilterOptions::Validate() const {
  if (d_safe && (!(*d_safe >= 0) || !std::isfinite(*d_safe))) {
    throw std::invalid_argument("--d-safe must be a non-negative length in metres, got " +
                                std::to_string(*d_safe));
  }
  RequirePositive(step_linear, "--step-linear");
  RequirePositive(step_angle, "--step-angle");
}

std::vector<double> PlacingSteps(const PlacingSet& set, const TaskFilterOptions& options) {
  std::vector<double> steps;
  for (const PlacingFactor& f : set.factors()) {
    const auto& override_step =
        f.kind == PlacingFactor::Kind::kLinear ? options.step_linear : options.step_angle;
    steps.push_back(override_step.value_or(f.step));
  }
  return steps;
}

Eigen::AlignedBox3d GripperReach(const std::vector<Grasp>& grasps,
                                 const std::vector<Placement>& placements,
                                 const Eigen::Isometry3d& X_WO0, const GripperModel& gripper) {
  Eigen::AlignedBox3d reach;
  const Eigen::Vector3d centre_G = gripper.BoundingSphereCentre();
  const Eigen::Vector3d radius = Eigen::Vector3d::Constant(gripper.BoundingSphereRadius());
  const Eigen::Isometry3d X_O0W = X_WO0.inverse();
  for (const Grasp& grasp : grasps) {
    const Eigen::Vector3d c0 = grasp.X_WG * centre_G;
    reach.extend(c0 - radius).extend(c0 + radius);
    const Eigen::Vector3d c_O = X_O0W * c0;
    for (const Placement& placement : placements) {
      const Eigen::Vector3d c = placement.X_WOf * c_O;
      reach.extend(c - radius).extend(c + radius);
    }
  }
  return reach;
}

TaskFilterRun PrepareTaskFilter(const Scene& scene, std::vector<Grasp> grasps,
                                const TaskFilterOptions& options) {
  options.Validate();
  scene.sdf.Validate();
  const auto start = std::chrono::steady_clock::now();
  TaskFilterRun run;
  run.grasps = std::move(grasps);
  run.mode = options.mode;
  run.d_safe = options.d_safe.value_or(scene.d_safe);
  run.steps = PlacingSteps(scene.placing_set, options);
  run.placements = scene.placing_set.Sample(run.steps);

  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  run.covering_radius = gripper.CoveringRadius();
  const Environment environment(scene.environment);

  Eigen::AlignedBox3d near_environment = environment.Bounds();
  near_environment.min().array() -= scene.sdf.padding;
  near_environment.max().array() += scene.sdf.padding;
  const Eigen::AlignedBox3d region =
      GripperReach(run.grasps, run.placements, scene.object.X_WO0, gripper)
          .intersection(near_environment);
  std::shared_ptr<const SignedDistanceField> field = environment.field();
  run.exact_field = field;
  const auto grid_start = std::chrono::steady_clock::now();
  if (!region.isEmpty()) {
    ProgressBar bar("sdf grid (nodes)", 0, options.progress);
    run.grid = GridSdf::Build(field, region, scene.sdf.voxel,
                              static_cast<size_t>(scene.sdf.max_memory_mb * 1e6), kDefaultExactBand,
                              bar.Callback());
    field = run.grid;
  }
  run.grid_seconds = SecondsSince(grid_start);

  run.checker = std::make_shared<const ClearanceChecker>(field, environment.representative_points(),
                                                         gripper, options.mode, run.d_safe);
  run.total_seconds = SecondsSince(start);
  return run;
}

TaskFilterRun RunTaskFilter(const Scene& scene, std::vector<Grasp> grasps,
                            const TaskFilterOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.all_placements) {
    const double poses = static_cast<double>(grasps.size()) *
                         scene.placing_set.SampleCount(PlacingSteps(scene.placing_set, options));
    if (poses > kMaxFullMapPoses) {
      std::ostringstream m;
      m << "--all-placements would check " << grasps.size() << " grasps x "
        << static_cast<long long>(poses / grasps.size())
        << " placements = " << static_cast<long long>(poses)
        << " gripper poses, more than the cap of " << static_cast<long long>(kMaxFullMapPoses)
        << "; use larger steps or fewer grasps, or drop --all-placements";
      throw std::invalid_argument(m.str());
    }
  }
  TaskFilterRun run = PrepareTaskFilter(scene, std::move(grasps), options);
  DiscreteFilterOptions filter_options;
  filter_options.all_placements = options.all_placements;
  ProgressBar bar("filter (grasps)", static_cast<long>(run.grasps.size()), options.progress);
  filter_options.progress = &bar;
  run.filter = RunDiscreteFilter(run.grasps, run.placements, scene.object.X_WO0, *run.checker,
                                 filter_options);
  run.total_seconds = SecondsSince(start);
  return run;
}

}  // namespace placegrasp
