#include "core/filter/result_json.h"

#include "core/io/json_pose.h"

namespace placegrasp {

nlohmann::json ResultToJson(const Scene& scene, const FilterRun& run) {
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
                  {"placements_checked", d.search.placements_checked},
                  {"sdf_queries", d.sdf_queries()}};
    if (!g.part.empty()) entry["part"] = g.part;
    if (!g.source.empty()) entry["source"] = g.source;
    if (d.search.feasible_placements >= 0) {
      entry["feasible_placements"] = d.search.feasible_placements;
    }
    if (d.searched) {
      entry["search"] = {{"status", ToString(d.search.status)},
                         {"iterations", d.search.iterations}};
    }
    if (const auto& w = d.witness()) {
      entry["witness"] = {{"placement_index", w->placement_index},
                          {"theta", VectorToJson(w->theta)},
                          {"x_f", PoseToJson(w->X_WOf)},
                          {"g_f", PoseToJson(w->X_WGf)},
                          {"place_clearance", w->place_clearance}};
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
      {"method", run.method},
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

}  // namespace placegrasp
