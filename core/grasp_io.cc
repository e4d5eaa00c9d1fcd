// Grasp files (DESIGN §6): JSON {frame, grasps: [{pose, width, quality, part?, source?}]}.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/grasp.h"
#include "core/json_pose.h"
#include "core/pose.h"

namespace placegrasp {
namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& path, const std::string& key,
                       const std::string& message) {
  throw std::invalid_argument(path + ": " + key + ": " + message);
}

void ExpectKeys(const std::string& path, const json& object, const std::string& key,
                const std::set<std::string>& allowed) {
  if (!object.is_object()) Fail(path, key, "expected a JSON object");
  for (const auto& [name, value] : object.items()) {
    if (!allowed.count(name)) {
      std::string expected;
      for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
      Fail(path, key + "." + name, "unknown key; expected one of " + expected);
    }
  }
}

double Number(const std::string& path, const json& object, const std::string& name,
              const std::string& key) {
  if (!object.contains(name)) Fail(path, key + "." + name, "missing; this key is required");
  const json& value = object[name];
  if (!value.is_number()) Fail(path, key + "." + name, "expected a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) Fail(path, key + "." + name, "must be finite");
  return v;
}

}  // namespace

std::vector<Grasp> LoadGrasps(const std::string& path, const Eigen::Isometry3d& X_WO0,
                              double max_opening) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("grasps file '" + path + "' cannot be opened");
  const json root = ParseJson(in, "grasps file '" + path + "'");
  ExpectKeys(path, root, "(top level)", {"frame", "grasps"});
  std::string frame = "world";
  if (root.contains("frame")) {
    if (!root["frame"].is_string()) Fail(path, "frame", "expected \"world\" or \"object\"");
    frame = root["frame"].get<std::string>();
    if (frame != "world" && frame != "object") {
      Fail(path, "frame", "is '" + frame + "'; expected \"world\" or \"object\"");
    }
  }
  if (!root.contains("grasps") || !root["grasps"].is_array()) {
    Fail(path, "grasps", "expected a list of grasps");
  }
  std::vector<Grasp> grasps;
  for (size_t i = 0; i < root["grasps"].size(); ++i) {
    const json& g = root["grasps"][i];
    const std::string key = "grasps[" + std::to_string(i) + "]";
    ExpectKeys(path, g, key, {"pose", "width", "quality", "part", "source"});
    Grasp grasp;
    grasp.id = static_cast<int>(i);
    if (!g.contains("pose")) Fail(path, key + ".pose", "missing; this key is required");
    try {
      grasp.X_WG = PoseFromJson(g["pose"], key + ".pose");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
    if (frame == "object") grasp.X_WG = X_WO0 * grasp.X_WG;
    grasp.width = Number(path, g, "width", key);
    if (grasp.width < 0 || grasp.width > max_opening) {
      std::ostringstream m;
      m << "is " << grasp.width << " m, outside the gripper's opening [0, " << max_opening << "]";
      Fail(path, key + ".width", m.str());
    }
    grasp.quality = Number(path, g, "quality", key);
    if (grasp.quality < 0 || grasp.quality > 1) Fail(path, key + ".quality", "must be in [0, 1]");
    for (const char* name : {"part", "source"}) {
      if (!g.contains(name)) continue;
      if (!g[name].is_string()) Fail(path, key + "." + name, "expected a string");
      (name[0] == 'p' ? grasp.part : grasp.source) = g[name].get<std::string>();
    }
    grasps.push_back(grasp);
  }
  return grasps;
}

std::string GraspsToJson(const std::vector<Grasp>& grasps) {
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
