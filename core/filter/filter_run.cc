#include "core/filter/filter_run.h"

#include <algorithm>
#include <chrono>

#include "core/grasps/held_grasp.h"
#include "core/sdf/environment.h"
#include "core/util/invalid_field.h"
#include "core/util/wall_clock.h"

namespace placegrasp {

void FilterSettings::Validate() const {
  if (d_safe) CheckDSafe(*d_safe);
  if (step_linear) CheckStep(*step_linear, "step_linear");
  if (step_angle) CheckStep(*step_angle, "step_angle");
  if (object_margin) RequireNonNegativeLength(*object_margin, "object_margin");
  if (object_margin && object_clearance == false) {
    throw InvalidField(
        "object_margin",
        "turns object clearance on, so it cannot go with object clearance off; drop one");
  }
}

ObjectClearanceSettings ObjectClearanceFor(const Scene& scene, const FilterSettings& settings) {
  ObjectClearanceSettings object = scene.object_clearance;
  if (settings.object_clearance) object.check = *settings.object_clearance;
  if (settings.object_margin) {
    object.check = true;
    object.margin = *settings.object_margin;
  }
  if (!object.except && scene.task) object.except = scene.task->support;
  return object;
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

namespace {

// The environment parts the object is checked against: all but the excepted.
std::vector<EnvironmentPart> PartsBesides(const std::vector<EnvironmentPart>& parts,
                                          const std::vector<std::string>& except) {
  std::vector<EnvironmentPart> kept;
  for (const std::string& name : except) {
    const bool known = std::any_of(parts.begin(), parts.end(),
                                   [&](const EnvironmentPart& p) { return p.name == name; });
    if (!known) {
      throw InvalidField("object_clearance.except", "no environment part is named '" + name + "'");
    }
  }
  for (const EnvironmentPart& part : parts) {
    if (std::find(except.begin(), except.end(), part.name) == except.end()) kept.push_back(part);
  }
  if (kept.empty()) {
    throw InvalidField("object_clearance.except",
                       "leaves no environment part to check the object against; except fewer "
                       "parts or turn object_clearance off");
  }
  return kept;
}

// The box the object reaches at every placement and along its leg into it.
Eigen::AlignedBox3d ObjectReach(const TriangleMesh& mesh_O,
                                const std::vector<Placement>& placements,
                                const Eigen::Vector3d& leg_W) {
  const Eigen::AlignedBox3d bounds = mesh_O.Bounds();
  const Eigen::Vector3d centre = bounds.center();
  const Eigen::Vector3d radius = Eigen::Vector3d::Constant(0.5 * bounds.diagonal().norm());
  Eigen::AlignedBox3d reach;
  for (const Placement& placement : placements) {
    const Eigen::Vector3d c = placement.X_WOf * centre;
    reach.extend(c - radius).extend(c + radius);
    reach.extend(c - leg_W - radius).extend(c - leg_W + radius);
  }
  return reach;
}

// The grid of `field` over `reach` clipped to the field's bounds plus the padding; null when
// they do not meet.
std::shared_ptr<const GridSdf> GridOver(std::shared_ptr<const SignedDistanceField> field,
                                        const Eigen::AlignedBox3d& reach, const SdfOptions& sdf,
                                        const char* label, bool progress) {
  Eigen::AlignedBox3d near = field->Bounds();
  near.min().array() -= sdf.padding;
  near.max().array() += sdf.padding;
  const Eigen::AlignedBox3d region = reach.intersection(near);
  if (region.isEmpty()) return nullptr;
  ProgressBar bar(label, 0, progress);
  // A cap beyond 9e18 bytes is no cap; clamped, since a cast of a larger double would wrap.
  const double cap_bytes = std::min(sdf.max_memory_mb * 1e6, 9e18);
  return GridSdf::Build(field, region, sdf.voxel, static_cast<size_t>(cap_bytes), kDefaultExactBand,
                        bar.Callback());
}

void PrepareObjectClearance(const Scene& scene, const ObjectClearanceSettings& settings,
                            bool check_motions, bool progress, FilterRun* run) {
  const auto start = std::chrono::steady_clock::now();
  settings.Validate();
  for (const EnvironmentPart& part : scene.environment) {
    if (part.sensed) {
      throw InvalidField("object_clearance",
                         "cannot except the object's support from a sensed environment (one "
                         "field for every body it saw); turn object_clearance off");
    }
  }
  if (!settings.except) {
    throw InvalidField("object_clearance.except",
                       "names no support, and this scene's task states none; name the parts the "
                       "object rests on or goes into (or `except: []` to check against all)");
  }
  const Environment environment(PartsBesides(scene.environment, *settings.except));
  const Eigen::Vector3d leg_W =
      check_motions ? Eigen::Vector3d(scene.motion.place_leg * scene.motion.place_direction)
                    : Eigen::Vector3d::Zero();
  // The two grids share the memory cap.
  SdfOptions sdf = scene.sdf;
  if (run->grid) sdf.max_memory_mb -= static_cast<double>(run->grid->MemoryBytes()) / 1e6;
  const auto grid_start = std::chrono::steady_clock::now();
  run->object_grid =
      GridOver(environment.field(), ObjectReach(scene.object.mesh_O, run->placements, leg_W), sdf,
               "object sdf grid (nodes)", progress);
  run->grid_seconds += SecondsSince(grid_start);
  run->object_exact_field = environment.field();
  std::shared_ptr<const SignedDistanceField> field = environment.field();
  if (run->object_grid) field = run->object_grid;
  run->object = std::make_shared<const ObjectClearanceChecker>(
      field, environment.representative_points(), scene.object.mesh_O, settings, run->mode, leg_W);
  run->object_at_placements = run->object->CheckAll(run->placements);
  run->object_seconds = SecondsSince(start);
}

}  // namespace

void RequireCertifiable(const std::vector<EnvironmentPart>& environment, ClearanceMode mode) {
  if (mode != ClearanceMode::kConservative) return;
  for (const EnvironmentPart& part : environment) {
    if (part.sensed && part.shape == EnvironmentPart::Shape::kMesh) {
      throw std::invalid_argument(
          "conservative mode cannot certify clearance against '" + part.name +
          "': it is a Poisson reconstruction, a smooth surface fitted between the measured "
          "points that may pass inside thin or unseen geometry, so no bound on its distances "
          "holds; filter with --mode nominal, or build the environment with sensing method "
          "tsdf, whose unobserved space counts as occupied");
    }
  }
}

FilterRun PrepareFilter(const Scene& scene, std::vector<Grasp> grasps,
                        const FilterSettings& settings) {
  settings.Validate();
  scene.sdf.Validate();
  RequireCertifiable(scene.environment, settings.mode);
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

  std::shared_ptr<const SignedDistanceField> field = environment.field();
  run.exact_field = field;
  const auto grid_start = std::chrono::steady_clock::now();
  run.grid = GridOver(field,
                      GripperReach(run.grasps, run.placements, scene.object.X_WO0, gripper,
                                   check_motions ? &scene.motion : nullptr),
                      scene.sdf, "sdf grid (nodes)", settings.progress);
  if (run.grid) field = run.grid;
  run.grid_seconds = SecondsSince(grid_start);

  run.checker = std::make_shared<const ClearanceChecker>(field, environment.representative_points(),
                                                         gripper, settings.mode, run.d_safe);
  if (check_motions) {
    run.motions = std::make_shared<const MotionChecker>(*run.checker, scene.motion);
  }
  const ObjectClearanceSettings object = ObjectClearanceFor(scene, settings);
  if (object.check) PrepareObjectClearance(scene, object, check_motions, settings.progress, &run);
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
