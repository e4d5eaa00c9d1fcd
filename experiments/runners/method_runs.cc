#include "experiments/runners/method_runs.h"

#include <chrono>

#include "core/util/wall_clock.h"
#include "solvers/placement_methods.h"

namespace placegrasp {

bool SodgFeasible(const std::string& task, const std::string& part) {
  if (task == "mug-hanging") return part != "handle";
  if (task == "mug-placing") return part != "body";
  return part == "top";
}

MethodRun RunMethod(const std::string& method, const std::string& task, const Scene& scene,
                    const FilterRun& prepared, double max_seconds, double step_scale,
                    PlacementOrder order) {
  const std::vector<Grasp>& grasps = prepared.grasps;
  MethodRun run;
  const auto start = std::chrono::steady_clock::now();
  run.feasible.assign(grasps.size(), 0);
  run.witness.assign(grasps.size(), std::nullopt);
  if (const auto baseline = FindValue(kBaselineNames, method)) {
    for (size_t i = 0; i < grasps.size(); ++i) {
      run.feasible[i] =
          *baseline == Baseline::kVanilla
              ? DecidePick(grasps[i], *prepared.checker, prepared.motions.get()).feasible()
              : SodgFeasible(task, grasps[i].part);
    }
    run.seconds = SecondsSince(start);
    return run;
  }
  run.skipped = UnavailableReason(method);
  if (!run.skipped.empty()) return run;
  if (KindOf(method) != MethodKind::kSampling && !scene.placing_set.parametrised()) {
    run.skipped = "only the discrete search takes a list of poses";
    return run;
  }
  MethodSettings settings;
  settings.solver.max_seconds = max_seconds;
  settings.placement_order = order;
  if (step_scale != 1) {
    for (const double step : prepared.steps)
      settings.solver.discrete_steps.push_back(step_scale * step);
  }
  const auto search = MakePlacementSearch(method, scene, prepared, settings);
  const FilterResult result =
      FilterGrasps(grasps, scene.object.X_WO0, *prepared.checker, *search, prepared.motions.get());
  for (size_t i = 0; i < grasps.size(); ++i) {
    run.feasible[i] = result.decisions[i].feasible();
    if (run.feasible[i]) run.witness[i] = result.decisions[i].witness()->X_WOf;
  }
  run.seconds = SecondsSince(start);
  return run;
}

}  // namespace placegrasp
