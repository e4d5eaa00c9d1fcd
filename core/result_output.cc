#include "core/result_output.h"

#include <map>

#include "core/json_pose.h"

namespace placegrasp {

nlohmann::json ResultToJson(const Scene& scene, const TaskFilterRun& run,
                            const std::string& method) {
  using nlohmann::json;
  json grasps = json::array();
  long counts[3] = {0, 0, 0};
  for (size_t i = 0; i < run.grasps.size(); ++i) {
    const Grasp& g = run.grasps[i];
    const GraspDecision& d = run.filter.decisions[i];
    ++counts[static_cast<int>(d.verdict)];
    json entry = {{"id", g.id},
                  {"quality", g.quality},
                  {"width", g.width},
                  {"pose", PoseToJson(g.X_WG)},
                  {"pick_clearance", d.pick_clearance},
                  {"feasible", d.feasible()},
                  {"reason", ToString(d.verdict)},
                  {"placements_checked", d.placements_checked},
                  {"sdf_queries", d.sdf_queries}};
    if (!g.part.empty()) entry["part"] = g.part;
    if (!g.source.empty()) entry["source"] = g.source;
    if (d.feasible_placements >= 0) entry["feasible_placements"] = d.feasible_placements;
    if (!d.solver_status.empty()) {
      entry["solver"] = {{"status", d.solver_status}, {"iterations", d.iterations}};
    }
    if (d.witness) {
      entry["witness"] = {{"placement_index", d.witness->placement_index},
                          {"theta", VectorToJson(d.witness->theta)},
                          {"x_f", PoseToJson(d.witness->X_WOf)},
                          {"g_f", PoseToJson(d.witness->X_WGf)},
                          {"place_clearance", d.witness->place_clearance}};
    }
    grasps.push_back(entry);
  }
  json sdf = {{"voxel", scene.sdf.voxel},
              {"padding", scene.sdf.padding},
              {"sample_spacing", scene.sdf.sample_spacing},
              {"covering_radius", run.covering_radius}};
  if (run.grid) {
    const GridLattice& l = run.grid->lattice();
    sdf["grid"] = {{"origin", VectorToJson(l.origin)},
                   {"dims", {l.dims.x(), l.dims.y(), l.dims.z()}},
                   {"bytes", run.grid->MemoryBytes()},
                   {"interpolation_error_bound", run.grid->InterpolationErrorBound()}};
  } else {
    sdf["grid"] = nullptr;  // every query was answered by the exact field
  }
  json steps = json::array();
  for (double s : run.steps) steps.push_back(s);
  return {
      {"method", method},
      {"mode", ToString(run.mode)},
      {"d_safe", run.d_safe},
      {"checks", {"pick_clearance", "place_clearance"}},
      {"scene", scene.path},
      {"selected", run.filter.selected >= 0 ? grasps[run.filter.selected] : json(nullptr)},
      {"counts",
       {{"grasps", run.grasps.size()},
        {"feasible", counts[static_cast<int>(GraspVerdict::kOk)]},
        {"pick_collision", counts[static_cast<int>(GraspVerdict::kPickCollision)]},
        {"no_feasible_placement", counts[static_cast<int>(GraspVerdict::kNoFeasiblePlacement)]},
        {"placements", run.placements.size()}}},
      {"placing_set",
       {{"kind", scene.placing_set.parametrised() ? "parametrised" : "poses"}, {"steps", steps}}},
      {"sdf", sdf},
      {"timings",
       {{"grid_build_s", run.grid_seconds},
        {"filter_s", run.filter.seconds},
        {"total_s", run.total_seconds}}},
      {"grasps", grasps}};
}

TriangleMesh ResultVisualisation(const Scene& scene, const TaskFilterRun& run) {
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
    const Witness& w = *run.filter.decisions[run.filter.selected].witness;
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
