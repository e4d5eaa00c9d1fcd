#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/filter/filter_run.h"
#include "core/placement/placement_order.h"
#include "core/scene/scene.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// The paper's baselines, which decide without a placement search: Vanilla (the pick check,
/// Eq. 1c, alone: "only considering the picking condition") and the rule-based stand-in for
/// SODG (SodgFeasible). FindValue(kBaselineNames, method) tells a baseline from a placement
/// method.
enum class Baseline { kVanilla, kSodg };
inline constexpr EnumName<Baseline> kBaselineNames[] = {{Baseline::kVanilla, "vanilla"},
                                                        {Baseline::kSodg, "sodg"}};

/// Whether the SODG stand-in calls a grasp on `part` feasible (the paper's semantic rules):
/// hanging needs a grasp off the handle, placing one off the body, insertion a top-down one.
bool SodgFeasible(const std::string& task, const std::string& part);

/// One method's decisions on every candidate.
struct MethodRun {
  std::vector<char> feasible;
  /// Per grasp: the placement the method found (x_f); empty for a baseline, which searches
  /// none, and for an infeasible grasp.
  std::vector<std::optional<Eigen::Isometry3d>> witness;
  double seconds = 0;
  std::string skipped;  ///< why the method did not run, or empty
};

/// The method's decisions on the candidates of `prepared` (PrepareFilter of `scene`, whose
/// placing set may be any kind; the methods share it, so its grid build is not in their
/// times). Continuous solvers are capped at `max_seconds` per grasp. A `step_scale` other than
/// 1 has the discrete search sample the set at that multiple of the run's steps, and `order`
/// sets the order it walks them in.
MethodRun RunMethod(const std::string& method, const std::string& task, const Scene& scene,
                    const FilterRun& prepared, double max_seconds, double step_scale = 1,
                    PlacementOrder order = PlacementOrder::kGrid);

}  // namespace placegrasp
