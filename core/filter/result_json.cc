#include "core/filter/result_json.h"

#include <vector>

#include "core/io/json_pose.h"

namespace placegrasp {

namespace {

nlohmann::json SegmentToJson(const SegmentClearance& segment) {
  nlohmann::json out = {{"clear", segment.clear}, {"clearance", segment.clearance}};
  if (!segment.clear) out["blocked_at"] = segment.blocked_at;
  return out;
}

nlohmann::json MotionsToJson(const MotionSettings& motion) {
  return {
      {"approach", motion.approach},   {"lift", motion.lift},
      {"place_leg", motion.place_leg}, {"retreat", motion.retreat},
      {"release", motion.release},     {"place_direction", VectorToJson(motion.place_direction)}};
}

nlohmann::json ObjectClearanceToJson(const FilterRun& run) {
  if (!run.object) return "off";
  const ObjectClearanceSettings& settings = run.object->settings();
  return {{"margin", settings.margin},
          {"spacing", settings.spacing},
          {"covering_radius", run.object->sample_covering_radius()},
          {"samples", run.object->samples_O().size()},
          {"except", settings.except.value_or(std::vector<std::string>())},
          {"blocked_placements", ObjectClearanceChecker::CountBlocked(run.object_at_placements)}};
}

}  // namespace

nlohmann::json ResultToJson(const Scene& scene, const FilterRun& run) {
  using nlohmann::json;
  json grasps = json::array();
  for (size_t i = 0; i < run.grasps.size(); ++i) {
    const Grasp& g = run.grasps[i];
    const GraspDecision& d = run.filter.decisions[i];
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
    if (d.approach || d.lift) {
      json& motions = entry["motions"];
      if (d.approach) motions["approach"] = SegmentToJson(*d.approach);
      if (d.lift) motions["lift"] = SegmentToJson(*d.lift);
    }
    if (d.searched) {
      entry["search"] = {{"status", ToString(d.search.status)},
                         {"iterations", d.search.iterations}};
      if (!d.search.certificate.empty()) entry["search"]["certificate"] = d.search.certificate;
      if (run.motions) {
        entry["search"]["blocked_place_legs"] = d.search.blocked_legs;
        entry["search"]["blocked_retreats"] = d.search.blocked_retreats;
      }
    }
    if (const auto& w = d.witness()) {
      entry["witness"] = {{"placement_index", w->placement_index},
                          {"theta", VectorToJson(w->theta)},
                          {"x_f", PoseToJson(w->X_WOf)},
                          {"g_f", PoseToJson(w->X_WGf)},
                          {"place_clearance", w->place_clearance}};
      if (run.motions) {
        entry["witness"]["place_leg_clearance"] = w->place_leg_clearance;
        entry["witness"]["retreat_clearance"] = w->retreat_clearance;
      }
      if (run.object) {
        entry["witness"]["object_clearance"] = w->object_clearance;
        entry["witness"]["object_leg_clearance"] = w->object_leg_clearance;
      }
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
  json checks = {"pick_clearance", "place_clearance"};
  if (run.motions) {
    for (const char* motion : {"approach", "lift", "place_leg", "retreat"})
      checks.push_back(motion);
  }
  if (run.object) {
    checks.push_back("object_clearance");
    if (run.motions) checks.push_back("object_place_leg");
  }
  const std::vector<long> counts = run.filter.VerdictCounts();
  json counts_json = {{"grasps", run.grasps.size()}, {"placements", run.placements.size()}};
  for (const auto& [verdict, name] : kGraspVerdictNames) {
    counts_json[verdict == GraspVerdict::kOk ? "feasible" : name] =
        counts[static_cast<int>(verdict)];
  }
  return {{"method", run.method},
          {"mode", ToString(run.mode)},
          {"d_safe", run.d_safe},
          {"checks", checks},
          {"motion", run.motions ? MotionsToJson(run.motions->settings()) : json("none")},
          {"object_clearance", ObjectClearanceToJson(run)},
          {"scene", scene.path},
          {"gripper",
           {{"preset", scene.gripper.preset},
            {"file", scene.gripper.file.empty() ? json(nullptr) : json(scene.gripper.file)}}},
          {"selected", run.filter.selected >= 0 ? grasps[run.filter.selected] : json(nullptr)},
          {"counts", counts_json},
          {"placing_set",
           {{"kind", scene.placing_set.parametrised() ? "parametrised" : "poses"},
            {"steps", steps},
            {"order", ToString(run.placement_order)}}},
          {"sdf", sdf},
          {"timings",
           {{"grid_build_s", run.grid_seconds},
            {"filter_s", run.filter.seconds},
            {"total_s", run.total_seconds}}},
          {"grasps", grasps}};
}

}  // namespace placegrasp
