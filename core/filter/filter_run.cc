#include "core/filter/filter_run.h"

#include <chrono>

#include "core/grasps/held_grasp.h"
#include "core/sdf/environment.h"
#include "core/util/wall_clock.h"

namespace placegrasp {

void FilterSettings::Validate() const {
  if (d_safe) CheckDSafe(*d_safe);
  if (step_linear) CheckStep(*step_linear, "step_linear");
  if (step_angle) CheckStep(*step_angle, "step_angle");
}

std::vector<double> PlacingSteps(const PlacingSet& set, const FilterSettings& settings) {
  std::vector<double> steps;
  for (const PlacingFactor& f : set.factors()) {
    const auto& override_step =
        f.kind == PlacingFactor::Kind::kLinear ? settings.step_linear : settings.step_angle;
    steps.push_back(override_step.value_or(f.step));
  }
  return steps;
}

Eigen::AlignedBox3d GripperReach(const std::vector<Grasp>& grasps,
                                 const std::vector<Placement>& placements,
                                 const Eigen::Isometry3d& X_WO0, const GripperModel& gripper,
                                 const MotionSettings* motions) {
  Eigen::AlignedBox3d reach;
  const Eigen::Vector3d centre_G = gripper.BoundingSphereCentre();
  const Eigen::Vector3d radius = Eigen::Vector3d::Constant(gripper.BoundingSphereRadius());
  const auto add = [&](const Eigen::Isometry3d& X_WG) {
    const Eigen::Vector3d c = X_WG * centre_G;
    reach.extend(c - radius).extend(c + radius);
  };
  const auto add_segment = [&](const GripperSegment& segment) {
    add(segment.At(0));
    add(segment.At(1));
  };
  for (const Grasp& grasp : grasps) {
    add(grasp.X_WG);
    if (motions) {
      const GraspMotions pick = MotionsOf(grasp.X_WG, grasp.X_WG, *motions);
      add_segment(pick.approach);
      add_segment(pick.lift);
    }
    const HeldGrasp held(X_WO0, grasp.X_WG);
    for (const Placement& placement : placements) {
      const Eigen::Isometry3d X_WGf = held.GripperAt(placement.X_WOf);
      add(X_WGf);
      if (motions) {
        const GraspMotions place = MotionsOf(X_WGf, X_WGf, *motions);
        add_segment(place.place_leg);
        add_segment(place.retreat);
      }
    }
  }
  return reach;
}

FilterRun PrepareFilter(const Scene& scene, std::vector<Grasp> grasps,
                        const FilterSettings& settings) {
  settings.Validate();
  scene.sdf.Validate();
  const auto start = std::chrono::steady_clock::now();
  FilterRun run;
  run.grasps = std::move(grasps);
  run.mode = settings.mode;
  run.d_safe = settings.d_safe.value_or(scene.d_safe);
  run.steps = PlacingSteps(scene.placing_set, settings);
  run.placements = scene.placing_set.Sample(run.steps);
  const bool check_motions =
      settings.motion ? *settings.motion == MotionMode::kChecked : scene.motion.check;
  if (check_motions) scene.motion.Validate();

  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  run.covering_radius = gripper.CoveringRadius();
  const Environment environment(scene.environment);

  Eigen::AlignedBox3d near_environment = environment.Bounds();
  near_environment.min().array() -= scene.sdf.padding;
  near_environment.max().array() += scene.sdf.padding;
  const Eigen::AlignedBox3d region = GripperReach(run.grasps, run.placements, scene.object.X_WO0,
                                                  gripper, check_motions ? &scene.motion : nullptr)
                                         .intersection(near_environment);
  std::shared_ptr<const SignedDistanceField> field = environment.field();
  run.exact_field = field;
  const auto grid_start = std::chrono::steady_clock::now();
  if (!region.isEmpty()) {
    ProgressBar bar("sdf grid (nodes)", 0, settings.progress);
    run.grid = GridSdf::Build(field, region, scene.sdf.voxel,
                              static_cast<size_t>(scene.sdf.max_memory_mb * 1e6), kDefaultExactBand,
                              bar.Callback());
    field = run.grid;
  }
  run.grid_seconds = SecondsSince(grid_start);

  run.checker = std::make_shared<const ClearanceChecker>(field, environment.representative_points(),
                                                         gripper, settings.mode, run.d_safe);
  if (check_motions) {
    run.motions = std::make_shared<const MotionChecker>(*run.checker, scene.motion);
  }
  run.total_seconds = SecondsSince(start);
  return run;
}

void DecideGrasps(const Scene& scene, const PlacementSearch& search, bool progress,
                  FilterRun* run) {
  ProgressBar bar("filter (grasps)", static_cast<long>(run->grasps.size()), progress);
  run->method = search.name();
  run->filter = FilterGrasps(run->grasps, scene.object.X_WO0, *run->checker, search,
                             run->motions.get(), &bar);
  run->total_seconds += run->filter.seconds;
}

}  // namespace placegrasp
