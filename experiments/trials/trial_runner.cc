#include "experiments/trials/trial_runner.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <map>
#include <memory>
#include <stdexcept>

#include "core/io/json_pose.h"
#include "core/util/invalid_field.h"
#include "core/util/progress_bar.h"
#include "sim/physics_model.h"

namespace placegrasp {
namespace {

using nlohmann::json;

struct Planned {
  Grasp grasp;
  Eigen::Isometry3d X_WOf;
};

Planned PlanOf(const json& entry, const Scene& scene) {
  const std::string where = "the result's grasp " + std::to_string(entry.value("id", -1));
  if (!entry.contains("witness") || entry["witness"].is_null()) {
    throw std::invalid_argument(where + " has no witness placement (it is infeasible: " +
                                entry.value("reason", std::string("no reason")) +
                                "); name a feasible grasp, or use --all");
  }
  Planned p;
  p.grasp.id = entry.at("id").get<int>();
  p.grasp.X_WG = PoseFromJson(entry.at("pose"), where + " pose");
  p.grasp.width = entry.at("width").get<double>();
  p.grasp.quality = entry.value("quality", 0.0);
  CheckGraspWidth(p.grasp.width, scene.gripper.max_opening);
  p.X_WOf = PoseFromJson(entry.at("witness").at("x_f"), where + " x_f");
  return p;
}

std::vector<Planned> Requested(const Scene& scene, const json& result,
                               const TrialRequest& request) {
  if (!result.is_object() || !result.contains("grasps") || !result["grasps"].is_array()) {
    throw std::invalid_argument(
        "the result has no list of grasps; give a result file written by placegrasp filter or "
        "demo");
  }
  const json& grasps = result["grasps"];
  std::vector<Planned> out;
  if (request.all) {
    for (const json& g : grasps) {
      if (g.value("feasible", false)) out.push_back(PlanOf(g, scene));
    }
    if (out.empty()) throw std::invalid_argument("the result has no feasible grasp to execute");
    return out;
  }
  int id = -1;
  if (request.grasp) {
    id = *request.grasp;
  } else if (result.contains("selected") && result["selected"].is_object()) {
    id = result["selected"].at("id").get<int>();
  } else {
    throw std::invalid_argument(
        "the result selected no grasp (none is feasible); name one with --grasp ID");
  }
  for (const json& g : grasps) {
    if (g.value("id", -1) == id) return {PlanOf(g, scene)};
  }
  throw std::invalid_argument("the result has no grasp " + std::to_string(id));
}

}  // namespace

void TrialRequest::Validate() const {
  if (grasp && all) throw InvalidField("grasp", "and --all exclude each other; give one");
  if (grasp && *grasp < 0) throw InvalidField("grasp", "must be a grasp id (0 or more)");
  physics.Validate();
}

TrialReport RunTrials(const Scene& scene, const json& result, const TrialRequest& request) {
  request.Validate();
  RequireTask(scene);
  const std::vector<Planned> planned = Requested(scene, result, request);
  TrialReport report;
  report.scene = scene.path;
  report.physics = request.physics;
  // One model, and one state per worker (a state is reset for each trial).
  const PhysicsModel model(scene, request.physics);
  report.pieces = model.MeasurePieces();
  report.trials.resize(planned.size());
  tbb::enumerable_thread_specific<std::unique_ptr<PhysicsState>> states;
  ProgressBar bar("trials", static_cast<long>(planned.size()), request.progress);
  tbb::parallel_for(size_t{0}, planned.size(), [&](size_t i) {
    std::unique_ptr<PhysicsState>& state = states.local();
    if (!state) state = std::make_unique<PhysicsState>(model);
    report.trials[i] =
        RunTrial(scene, *state, planned[i].grasp, planned[i].X_WOf, request.keyframes);
    bar.Advance();
  });
  return report;
}

json TrialReportToJson(const TrialReport& report) {
  json physics = report.physics.ToJson();
  json pieces = json::array();
  for (const auto& [name, e] : report.pieces) {
    pieces.push_back(
        {{"name", name},
         {"boxes", e.pieces},
         {"voxel", e.voxel},
         {"bound", e.bound},
         {"mesh_to_pieces", e.mesh_to_pieces},
         {"pieces_to_mesh", e.pieces_to_mesh},
         {"volume_ratio", std::isnan(e.volume_ratio) ? json() : json(e.volume_ratio)}});
  }
  physics["pieces"] = pieces;
  json trials = json::array();
  std::map<std::string, int> counts;
  int successes = 0;
  for (const TrialOutcome& t : report.trials) {
    json entry = {
        {"grasp", t.grasp},
        {"success", t.success},
        {"stage", ToString(t.stage)},
        {"reason", t.reason},
        {"final_pose", PoseToJson(t.X_WO_final)},
        {"error_from_x_f", {{"position", t.position_error}, {"rotation", t.rotation_error}}},
        {"sim_time", t.sim_time}};
    if (!t.keyframes.empty()) {
      json frames = json::array();
      for (const TrialKeyframe& k : t.keyframes) {
        frames.push_back({{"t", k.time},
                          {"stage", ToString(k.stage)},
                          {"object", PoseToJson(k.X_WO)},
                          {"gripper", PoseToJson(k.X_WG)},
                          {"width", k.width}});
      }
      entry["keyframes"] = frames;
    }
    trials.push_back(entry);
    ++counts[ToString(t.stage)];
    successes += t.success;
  }
  return {{"scene", report.scene},
          {"physics", physics},
          {"trials", trials},
          {"successes", successes},
          {"stages", counts}};
}

}  // namespace placegrasp
