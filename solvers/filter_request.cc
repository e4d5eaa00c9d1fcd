#include "solvers/filter_request.h"

#include <stdexcept>

#include "core/placement/discrete_search.h"

namespace placegrasp {

void FilterRequest::Validate() const {
  settings.Validate();
  method_settings.Validate(method);
  method_settings.RequireRead({method});
  const std::string missing = UnavailableReason(method);
  if (!missing.empty()) throw std::invalid_argument(missing);
}

FilterRun RunFilter(const Scene& scene, std::vector<Grasp> grasps, const FilterRequest& request) {
  request.Validate();
  if (request.method_settings.all_placements) {
    CheckFullMapSize(grasps.size(), scene.placing_set.SampleCount(
                                        PlacingSteps(scene.placing_set, request.settings)));
  }
  FilterRun run = PrepareFilter(scene, std::move(grasps), request.settings);
  run.placement_order = request.method_settings.placement_order;
  const auto search = MakePlacementSearch(request.method, scene, run, request.method_settings);
  DecideGrasps(scene, *search, request.settings.progress, &run);
  return run;
}

}  // namespace placegrasp
