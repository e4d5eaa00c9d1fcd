#include "output/result_viewer.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/grasps/gripper.h"
#include "core/io/json_pose.h"
#include "core/placement/grasp_motions.h"
#include "output/viewer_assets.h"
#include "output/viewer_page.h"

namespace placegrasp {
namespace {

using nlohmann::json;

// A member of the result file, or one sentence saying which is missing.
const json& Field(const json& object, const std::string& key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    throw std::invalid_argument(where + " has no '" + key +
                                "'; give a result file written by placegrasp filter or demo");
  }
  return object[key];
}

double Number(const json& object, const std::string& key, const std::string& where) {
  const json& value = Field(object, key, where);
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    throw std::invalid_argument(where + ": '" + key + "' must be a finite number");
  }
  return value.get<double>();
}

std::string Summary(const json& result, const json& grasps, int selected) {
  const std::string where = "the result";
  char line[256];
  std::snprintf(line, sizeof line, "%s search, %s clearance, d_safe %.4f m\n",
                Field(result, "method", where).get<std::string>().c_str(),
                Field(result, "mode", where).get<std::string>().c_str(),
                Number(result, "d_safe", where));
  std::string text = line;
  long feasible = 0;
  for (const json& g : grasps) feasible += g.at("feasible").get<bool>();
  std::snprintf(line, sizeof line, "%ld of %zu grasps task-feasible\n", feasible, grasps.size());
  text += line;
  if (selected >= 0) {
    std::snprintf(line, sizeof line, "selected: grasp %d, quality %.3f",
                  grasps[selected].at("id").get<int>(),
                  grasps[selected].at("quality").get<double>());
  } else {
    std::snprintf(line, sizeof line, "selected: none");
  }
  return text + line;
}

// The motions the result was checked with (its `motion` entry), or none: `"none"`, or a result
// written before motion checks existed.
std::optional<MotionSettings> CheckedMotions(const json& result) {
  if (!result.contains("motion") || !result["motion"].is_object()) return std::nullopt;
  const json& m = result["motion"];
  const std::string where = "the result's motion";
  MotionSettings motion;
  motion.approach = Number(m, "approach", where);
  motion.lift = Number(m, "lift", where);
  motion.place_leg = Number(m, "place_leg", where);
  motion.retreat = Number(m, "retreat", where);
  motion.release = Number(m, "release", where);
  const json& direction = Field(m, "place_direction", where);
  if (!direction.is_array() || direction.size() != 3) {
    throw std::invalid_argument(where + ": 'place_direction' must be 3 numbers");
  }
  for (int k = 0; k < 3; ++k) motion.place_direction[k] = direction[k].get<double>();
  try {
    motion.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  return motion;
}

// The gripper's pieces at `width`: boxes by size and pose, a mesh gripper's parts by their index
// in the page's gripper_parts and pose.
json BoxesJson(const GripperModel& gripper, double width) {
  json boxes = json::array();
  const std::vector<GripperPiece> pieces = gripper.Pieces(width);
  for (size_t i = 0; i < pieces.size(); ++i) {
    const GripperPiece& piece = pieces[i];
    if (piece.is_box()) {
      const Eigen::Vector3d& size = piece.box_size;
      boxes.push_back(
          {{"size", {size.x(), size.y(), size.z()}}, {"pose", ColumnMajor(piece.X_GP)}});
    } else {
      boxes.push_back({{"part", i}, {"pose", ColumnMajor(piece.X_GP)}});
    }
  }
  return boxes;
}

// The selected grasp's four motions as ghosts: kGhosts poses along each, from its start to its
// end, with the gripper at the width it moves at.
json MotionGhosts(const GripperModel& gripper, const MotionSettings& motion,
                  const Eigen::Isometry3d& g0, const Eigen::Isometry3d& g_f, double width) {
  constexpr int kGhosts = 6;
  const GraspMotions m = MotionsOf(g0, g_f, motion);
  const double released = ReleaseWidth(width, gripper.geometry().max_opening, motion);
  const std::pair<const char*, const GripperSegment*> segments[] = {{"approach", &m.approach},
                                                                    {"lift", &m.lift},
                                                                    {"place_leg", &m.place_leg},
                                                                    {"retreat", &m.retreat}};
  json out = json::array();
  for (const auto& [name, segment] : segments) {
    json poses = json::array();
    for (int k = 0; k < kGhosts; ++k)
      poses.push_back(ColumnMajor(segment->At(k / (kGhosts - 1.0))));
    out.push_back({{"name", name},
                   {"poses", poses},
                   {"boxes", BoxesJson(gripper, segment == &m.retreat ? released : width)}});
  }
  return out;
}

}  // namespace

std::string ResultViewerPage(const Scene& scene, const json& result, const std::string& title) {
  const json& grasps_in = Field(result, "grasps", "the result");
  if (!grasps_in.is_array()) throw std::invalid_argument("the result's 'grasps' must be a list");
  const json& selected_in = Field(result, "selected", "the result");
  if (!selected_in.is_null() && !selected_in.is_object()) {
    throw std::invalid_argument("the result's 'selected' must be null or a grasp");
  }
  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);

  json grasps = json::array();
  int selected = -1;
  for (size_t i = 0; i < grasps_in.size(); ++i) {
    const json& g = grasps_in[i];
    const std::string where = "the result's grasp " + std::to_string(i);
    const double width = Number(g, "width", where);
    if (!(width >= 0 && width <= scene.gripper.max_opening + 1e-9)) {
      throw std::invalid_argument(where + ": width " + std::to_string(width) +
                                  " m is outside the scene's gripper opening");
    }
    const json& feasible = Field(g, "feasible", where);
    if (!feasible.is_boolean())
      throw std::invalid_argument(where + ": 'feasible' must be a boolean");
    const std::string reason = g.contains("reason") && g["reason"].is_string()
                                   ? g["reason"].get<std::string>()
                                   : (feasible.get<bool>() ? "ok" : "infeasible");
    json entry = {{"id", Number(g, "id", where)},
                  {"quality", Number(g, "quality", where)},
                  {"feasible", feasible},
                  {"reason", reason},
                  {"g0", ColumnMajor(PoseFromJson(Field(g, "pose", where), where + " pose"))},
                  {"boxes", BoxesJson(gripper, width)}};
    if (g.contains("witness") && !g["witness"].is_null()) {
      const json& w = g["witness"];
      entry["witness"] = {
          {"x_f", ColumnMajor(PoseFromJson(Field(w, "x_f", where + " witness"), where + " x_f"))},
          {"g_f", ColumnMajor(PoseFromJson(Field(w, "g_f", where + " witness"), where + " g_f"))}};
    }
    if (!selected_in.is_null() && selected_in.value("id", json()) == g["id"]) {
      selected = static_cast<int>(i);
    }
    grasps.push_back(entry);
  }
  if (!selected_in.is_null() && selected < 0) {
    throw std::invalid_argument("the result's selected grasp is not among its grasps");
  }

  const json& steps_in =
      Field(Field(result, "placing_set", "the result"), "steps", "the result's placing_set");
  std::vector<double> steps;
  for (const json& s : steps_in) steps.push_back(s.get<double>());
  const std::vector<Placement> placements = scene.placing_set.Sample(steps);
  json frames = json::array();
  const size_t stride = (placements.size() + kMaxPlacementFrames - 1) / kMaxPlacementFrames;
  for (size_t i = 0; i < placements.size(); i += std::max<size_t>(stride, 1)) {
    frames.push_back(ColumnMajor(placements[i].X_WOf));
  }

  json motions = json::array();
  const std::optional<MotionSettings> motion = CheckedMotions(result);
  if (motion && selected >= 0 && grasps_in[selected].contains("witness") &&
      !grasps_in[selected]["witness"].is_null()) {
    const json& g = grasps_in[selected];
    const std::string where = "the result's selected grasp";
    motions = MotionGhosts(gripper, *motion, PoseFromJson(Field(g, "pose", where), where),
                           PoseFromJson(Field(g["witness"], "g_f", where), where + " g_f"),
                           Number(g, "width", where));
  }

  TriangleMesh environment;
  for (const EnvironmentPart& part : scene.environment) environment.Append(part.WorldMesh());
  const Eigen::AlignedBox3d object_box = scene.object.mesh_O.Bounds();
  json data = {{"summary", Summary(result, grasps_in, selected)},
               {"environment", MeshJson(environment)},
               {"object", MeshJson(scene.object.mesh_O)},
               {"x0", ColumnMajor(scene.object.X_WO0)},
               {"grasps", grasps},
               {"selected", selected},
               {"motions", motions},
               {"placements", frames},
               {"placements_total", placements.size()},
               {"frame_size", 0.25 * object_box.sizes().maxCoeff()}};
  if (gripper.is_mesh()) {
    json parts = json::array();
    for (const GripperPart& part : scene.gripper.mesh->parts())
      parts.push_back(MeshJson(part.mesh_L));
    data["gripper_parts"] = parts;
  }

  return ViewerPage(title, data, viewer_assets::kViewerScript);
}

std::string ResultFileViewerPage(const std::string& result_path) {
  const json result = ReadJsonFile(result_path, "result");
  try {
    const json& scene_field = Field(result, "scene", "the result");
    if (!scene_field.is_string() || scene_field.get<std::string>().empty()) {
      throw std::invalid_argument(
          "the result names no scene file; view results of scenes loaded from a file");
    }
    std::filesystem::path scene_path = scene_field.get<std::string>();
    const std::filesystem::path beside =
        std::filesystem::path(result_path).parent_path() / scene_path.filename();
    if (!std::filesystem::exists(scene_path) && std::filesystem::exists(beside)) {
      scene_path = beside;
    }
    Scene scene = LoadScene(scene_path.string());
    // A result judged with another gripper (--gripper) is drawn with it.
    const json gripper = result.value("gripper", json::object());
    if (gripper.contains("file") && gripper["file"].is_string()) {
      scene.gripper = ReadGripperFile(gripper["file"].get<std::string>());
    }
    return ResultViewerPage(scene, result, "placegrasp: " + result_path);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("result file '" + result_path + "': " + e.what());
  } catch (const json::exception& e) {  // a field of another type than the result format's
    throw std::invalid_argument("result file '" + result_path +
                                "' has a value of the wrong type (" + e.what() +
                                "); give a result file written by placegrasp filter or demo");
  }
}

}  // namespace placegrasp
