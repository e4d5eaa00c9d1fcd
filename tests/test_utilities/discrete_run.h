#pragma once

#include "core/filter/filter_run.h"
#include "core/placement/discrete_search.h"

namespace placegrasp::test {

/// The core filter with the paper's discrete search over the run's placements, for tests of
/// core that cannot use the registry (solvers/): PrepareFilter, then FilterGrasps (skipping the
/// placements the object clearance blocks, as the registry does).
inline FilterRun RunDiscreteFilter(const Scene& scene, std::vector<Grasp> grasps,
                                   const FilterSettings& settings = {}) {
  FilterRun run = PrepareFilter(scene, std::move(grasps), settings);
  DecideGrasps(scene, DiscreteSearch(run.placements, false, run.object_at_placements), false, &run);
  return run;
}

}  // namespace placegrasp::test
