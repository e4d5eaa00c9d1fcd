#pragma once

#include <vector>

#include "core/filter/filter_run.h"
#include "core/geometry/triangle_mesh.h"
#include "core/scene/scene.h"

namespace placegrasp {

/// One coloured mesh of the run: environment grey, object at x0 blue, every gripper at g0 green
/// (feasible) or red (infeasible); the selected grasp's gripper at g0 yellow, and at its witness
/// g_f yellow with the object at x_f light blue.
TriangleMesh ResultVisualisation(const Scene& scene, const FilterRun& run);

/// Grasp candidates on their object (Figure 3 of the paper): the object at x0 grey, each
/// gripper at g0 coloured by its `source` (one colour per view or detector, in order of first
/// appearance).
TriangleMesh GraspsVisualisation(const TriangleMesh& object_W, const std::vector<Grasp>& grasps,
                                 const GripperModel& gripper);

}  // namespace placegrasp
