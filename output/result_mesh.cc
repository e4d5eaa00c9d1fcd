#include "output/result_mesh.h"

#include <map>

namespace placegrasp {

TriangleMesh ResultVisualisation(const Scene& scene, const FilterRun& run) {
  const Eigen::Vector3f kGrey(0.6f, 0.6f, 0.6f), kObject(0.25f, 0.45f, 0.9f),
      kPlacedObject(0.55f, 0.75f, 1.0f), kFeasible(0.1f, 0.75f, 0.2f),
      kInfeasible(0.85f, 0.1f, 0.1f), kSelected(1.0f, 0.85f, 0.0f);
  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  TriangleMesh out;  // the parts' meshes only: no distance fields are needed here
  for (const EnvironmentPart& part : scene.environment) out.Append(part.WorldMesh());
  out.Paint(kGrey);
  const auto add = [&](TriangleMesh part, const Eigen::Vector3f& color) {
    part.Paint(color);
    out.Append(part);
  };
  add(scene.object.mesh_O.Transformed(scene.object.X_WO0), kObject);
  for (size_t i = 0; i < run.grasps.size(); ++i) {
    if (static_cast<int>(i) == run.filter.selected) continue;
    add(gripper.Mesh(run.grasps[i].width).Transformed(run.grasps[i].X_WG),
        run.filter.decisions[i].feasible() ? kFeasible : kInfeasible);
  }
  if (run.filter.selected >= 0) {
    const Grasp& g = run.grasps[run.filter.selected];
    const Witness& w = *run.filter.decisions[run.filter.selected].witness();
    add(gripper.Mesh(g.width).Transformed(g.X_WG), kSelected);
    add(gripper.Mesh(g.width).Transformed(w.X_WGf), kSelected);
    add(scene.object.mesh_O.Transformed(w.X_WOf), kPlacedObject);
  }
  return out;
}

TriangleMesh GraspsVisualisation(const TriangleMesh& object_W, const std::vector<Grasp>& grasps,
                                 const GripperModel& gripper) {
  const std::vector<Eigen::Vector3f> palette = {{0.9f, 0.2f, 0.15f}, {0.15f, 0.7f, 0.2f},
                                                {0.2f, 0.4f, 0.95f}, {0.95f, 0.75f, 0.1f},
                                                {0.7f, 0.3f, 0.85f}, {0.1f, 0.75f, 0.8f}};
  TriangleMesh out = object_W;
  out.Paint(Eigen::Vector3f(0.6f, 0.6f, 0.6f));
  std::map<std::string, size_t> colour_of;
  for (const Grasp& g : grasps) {
    const size_t colour = colour_of.emplace(g.source, colour_of.size()).first->second;
    TriangleMesh part = gripper.Mesh(g.width).Transformed(g.X_WG);
    part.Paint(palette[colour % palette.size()]);
    out.Append(part);
  }
  return out;
}

}  // namespace placegrasp
