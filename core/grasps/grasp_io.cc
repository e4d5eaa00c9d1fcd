// Grasp files (DESIGN §6): {frame, grasps: [{pose, width, quality, part?, source?}]}, written as
// JSON and read with the YAML reader (JSON is YAML), so errors name the file, line and key.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/geometry/pose.h"
#include "core/grasps/grasp.h"
#include "core/io/json_pose.h"
#include "core/io/yaml_reader.h"
#include "core/util/invalid_field.h"

namespace placegrasp {
namespace {

// Grasp files past this size are refused before parsing: a document tree of yaml-cpp takes
// about fifty times its text in memory. Larger sets belong in .npy (grasp_importers.h).
constexpr std::uintmax_t kMaxGraspFileBytes = 64u << 20;

std::vector<Grasp> ReadGrasps(const YamlReader& in, const Eigen::Isometry3d& X_WO0,
                              double max_opening) {
  const YAML::Node& root = in.root();
  in.ExpectMap(root, "", {"frame", "grasps"});
  std::string frame = "world";
  if (root["frame"]) {
    frame = in.String(root["frame"], "frame");
    if (frame != "world" && frame != "object") {
      in.Fail(root["frame"], "frame", "is '" + frame + "'; expected \"world\" or \"object\"");
    }
  }
  const YAML::Node list = in.Required(root, "grasps", "");
  if (!list.IsSequence()) in.Fail(list, "grasps", "expected a list of grasps");
  std::vector<Grasp> grasps;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node g = list[i];
    const std::string key = "grasps[" + std::to_string(i) + "]";
    in.ExpectMap(g, key, {"pose", "width", "quality", "part", "source"});
    Grasp grasp;
    grasp.id = static_cast<int>(i);
    grasp.X_WG = in.Pose(in.Required(g, "pose", key), key + ".pose");
    if (frame == "object") grasp.X_WG = X_WO0 * grasp.X_WG;
    grasp.width = in.Number(in.Required(g, "width", key), key + ".width");
    grasp.quality = in.Number(in.Required(g, "quality", key), key + ".quality");
    try {
      CheckGraspWidth(grasp.width, max_opening);
      CheckGraspQuality(grasp.quality);
    } catch (const InvalidField& e) {
      in.Fail(g[e.field()], key + "." + e.field(), e.problem());
    }
    if (g["part"]) grasp.part = in.String(g["part"], key + ".part");
    if (g["source"]) grasp.source = in.String(g["source"], key + ".source");
    grasps.push_back(grasp);
  }
  return grasps;
}

}  // namespace

void CheckGraspWidth(double width, double max_opening) {
  if (!(width >= 0) || !(width <= max_opening)) {
    throw InvalidField("width", "is " + FormatNumber(width) +
                                    " m, outside the gripper's opening [0, " +
                                    FormatNumber(max_opening) + "]");
  }
}

void CheckGraspQuality(double quality) {
  if (!(quality >= 0) || !(quality <= 1)) {
    throw InvalidField("quality", "is " + FormatNumber(quality) +
                                      ", outside [0, 1]; rescale the scores before importing");
  }
}

std::vector<Grasp> LoadGrasps(const std::string& path, const Eigen::Isometry3d& X_WO0,
                              double max_opening) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxGraspFileBytes) {
    throw std::invalid_argument("grasps file '" + path + "' has " + std::to_string(bytes >> 20) +
                                " MB, more than the " + std::to_string(kMaxGraspFileBytes >> 20) +
                                " MB a JSON grasp file may have; write large sets as .npy");
  }
  const YamlReader in(path, "grasps", "JSON");
  return in.Guarded("Grasp files", [&](const YamlReader& reader) {
    return ReadGrasps(reader, X_WO0, max_opening);
  });
}

std::string GraspsToJson(const std::vector<Grasp>& grasps) {
  using nlohmann::json;
  json root;
  root["frame"] = "world";
  root["grasps"] = json::array();
  for (const Grasp& g : grasps) {
    json entry = {{"pose", PoseToJson(g.X_WG)}, {"width", g.width}, {"quality", g.quality}};
    if (!g.part.empty()) entry["part"] = g.part;
    if (!g.source.empty()) entry["source"] = g.source;
    root["grasps"].push_back(entry);
  }
  return root.dump(1) + "\n";
}

}  // namespace placegrasp
