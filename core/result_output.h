#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/scene.h"
#include "core/task_filter.h"

namespace placegrasp {

/// The result file of `placegrasp filter` (DESIGN §6; fields documented in README "Result
/// format"). `method` names the placement search that produced it.
nlohmann::json ResultToJson(const Scene& scene, const TaskFilterRun& run,
                            const std::string& method);

/// One coloured mesh of the run: environment grey, object at x0 blue, every gripper at g0 green
/// (feasible) or red (infeasible); the selected grasp's gripper at g0 yellow, and at its witness
/// g_f yellow with the object at x_f light blue.
TriangleMesh ResultVisualisation(const Scene& scene, const TaskFilterRun& run);

/// Grasp candidates on their object (Figure 3 of the paper): the object at x0 grey, each
/// gripper at g0 coloured by its `source` (one colour per view or detector, in order of first
/// appearance).
TriangleMesh GraspsVisualisation(const TriangleMesh& object_W, const std::vector<Grasp>& grasps,
                                 const GripperModel& gripper);

}  // namespace placegrasp
