#include "core/io/json_pose.h"

#include <fstream>
#include <stdexcept>

#include "core/geometry/pose.h"

namespace placegrasp {
namespace {

std::vector<double> Numbers(const nlohmann::json& value, const std::string& what) {
  if (!value.is_array()) throw std::invalid_argument(what + " must be a list of numbers");
  std::vector<double> out;
  for (const auto& v : value) {
    if (!v.is_number()) throw std::invalid_argument(what + " must be a list of numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

}  // namespace

nlohmann::json ParseJson(std::istream& in, const std::string& what) {
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow
    throw std::invalid_argument(what + " is not valid JSON (" + e.what() + ")");
  }
}

Eigen::Isometry3d PoseFromJson(const nlohmann::json& value, const std::string& what) {
  if (!value.is_object()) {
    throw std::invalid_argument(what +
                                " must be an object {xyz, rpy}, {xyz, quat_wxyz} or "
                                "{matrix}");
  }
  PoseComponents pose;
  for (const auto& [key, entry] : value.items()) {
    if (key == "xyz") {
      pose.xyz = Numbers(entry, what + ".xyz");
    } else if (key == "rpy") {
      pose.rpy = Numbers(entry, what + ".rpy");
    } else if (key == "quat_wxyz") {
      pose.quat_wxyz = Numbers(entry, what + ".quat_wxyz");
    } else if (key == "matrix") {
      if (!entry.is_array()) throw std::invalid_argument(what + ".matrix must be 4 rows of 4");
      pose.matrix.emplace();
      for (size_t r = 0; r < entry.size(); ++r) {
        pose.matrix->push_back(Numbers(entry[r], what + ".matrix[" + std::to_string(r) + "]"));
      }
    } else {
      throw std::invalid_argument(what + "." + key +
                                  ": unknown key; expected one of matrix, quat_wxyz, rpy, xyz");
    }
  }
  return PoseFromComponents(pose, what);
}

nlohmann::json PoseToJson(const Eigen::Isometry3d& pose) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back(
        {pose.matrix()(r, 0), pose.matrix()(r, 1), pose.matrix()(r, 2), pose.matrix()(r, 3)});
  }
  return {{"matrix", rows}};
}

nlohmann::json VectorToJson(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

nlohmann::json ReadJsonFile(const std::string& path, const std::string& kind) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open " + kind + " file '" + path + "'");
  return ParseJson(in, kind + " file '" + path + "'");
}

}  // namespace placegrasp
