#include "output/trial_replay.h"

#include <stdexcept>

#include "core/grasps/gripper.h"
#include "core/io/json_pose.h"
#include "output/viewer_assets.h"
#include "output/viewer_page.h"

namespace placegrasp {

using nlohmann::json;

std::string TrialReplayPage(const Scene& scene, const json& document, const std::string& title) {
  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  // The pieces at width 0 and the direction each slides in (+y or −y of G), so the page opens
  // them to each keyframe's width (trials simulate sliding jaws only, physics_model.h).
  json boxes = json::array();
  for (const GripperPiece& piece : gripper.Pieces(0.0)) {
    json entry = {{"pose", ColumnMajor(piece.X_GP)}, {"slide", JawSlide(piece.side)}};
    if (piece.is_box()) {
      entry["size"] = {piece.box_size.x(), piece.box_size.y(), piece.box_size.z()};
    } else {
      entry["mesh"] = MeshJson(*piece.mesh);
    }
    boxes.push_back(entry);
  }
  if (!document.contains("trials") || !document["trials"].is_array()) {
    throw std::invalid_argument("the trial report has no list of trials");
  }
  json trials = json::array();
  for (const json& t : document["trials"]) {
    const std::string where = "trial of grasp " + std::to_string(t.value("grasp", -1));
    if (!t.contains("keyframes") || !t["keyframes"].is_array() || t["keyframes"].empty()) {
      throw std::invalid_argument(where + " has no keyframes; run the trial with a replay page");
    }
    json frames = json::array();
    for (const json& k : t["keyframes"]) {
      frames.push_back({{"t", k.at("t")},
                        {"stage", k.at("stage")},
                        {"object", ColumnMajor(PoseFromJson(k.at("object"), where + " object"))},
                        {"gripper", ColumnMajor(PoseFromJson(k.at("gripper"), where + " gripper"))},
                        {"width", k.at("width")}});
    }
    trials.push_back({{"grasp", t.at("grasp")},
                      {"success", t.at("success")},
                      {"stage", t.at("stage")},
                      {"reason", t.at("reason")},
                      {"keyframes", frames}});
  }
  TriangleMesh environment;
  for (const EnvironmentPart& part : scene.environment) environment.Append(part.WorldMesh());
  const json data = {{"environment", MeshJson(environment)},
                     {"object", MeshJson(scene.object.mesh_O)},
                     {"gripper", boxes},
                     {"trials", trials}};
  return ViewerPage(title, data, viewer_assets::kReplayScript);
}

}  // namespace placegrasp
