#pragma once

#include <string>
#include <vector>

#include "core/filter/filter_run.h"
#include "core/scene/scene.h"
#include "solvers/placement_methods.h"

namespace placegrasp {

/// What one filter run is asked to do (`placegrasp filter`, Python's `filter`): the placement
/// method, its settings and the overrides of the scene's settings. Front ends map their flags
/// or keywords to these fields; the field names are theirs too (d_safe is --d-safe and
/// d_safe=), so an InvalidField from Validate() reads in either.
struct FilterRequest {
  std::string method = "discrete";
  FilterSettings settings;
  MethodSettings method_settings;
  /// @throws InvalidField naming the field out of range or the unknown method;
  /// std::invalid_argument when the method was not built (saying what to install).
  void Validate() const;
};

/// The whole filter: PrepareFilter, the request's placement search, FilterGrasps (Eq. 1a–1e).
/// Everything the request asks is checked before the grid is built.
/// @throws std::invalid_argument for an invalid request, a continuous method on a list of
/// poses, a grid over the memory cap, or an all_placements map over kMaxFullMapPoses.
FilterRun RunFilter(const Scene& scene, std::vector<Grasp> grasps, const FilterRequest& request);

}  // namespace placegrasp
