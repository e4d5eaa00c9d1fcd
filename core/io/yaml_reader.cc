#include "core/io/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/geometry/pose.h"
#include "core/util/input_file.h"

namespace placegrasp {
namespace {

// yaml-cpp words a tab in an indent as "illegal map value" and the like; name the tab.
std::string TabIndentHint(const std::string& path, int line) {
  std::ifstream in(path);
  std::string text;
  for (int i = 0; i <= line; ++i) {
    if (!std::getline(in, text)) return "";
  }
  const std::string indent = text.substr(0, text.find_first_not_of(" \t"));
  return indent.find('\t') == std::string::npos
             ? ""
             : " (the line is indented with a tab, which YAML does not allow: indent with spaces)";
}

}  // namespace

YamlReader::YamlReader(const std::string& path, const std::string& kind, const std::string& format)
    : file_(path), directory_(std::filesystem::path(path).parent_path()) {
  RequireRegularFile(path, kind + " file");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAllFromFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ": not valid " +
                                format + ": " + e.msg + TabIndentHint(path, e.mark.line));
  }
  if (documents.size() > 1) {
    throw std::invalid_argument(path + ": holds " + std::to_string(documents.size()) +
                                " YAML documents (separated by `---`); a " + kind +
                                " file holds one");
  }
  if (!documents.empty()) root_ = documents[0];
}

void YamlReader::Fail(const YAML::Node& node, const std::string& key,
                      const std::string& message) const {
  const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
  throw std::invalid_argument(file_ + ":" + (line > 0 ? std::to_string(line) : "?") + ": " + key +
                              ": " + message);
}

void YamlReader::WrongType(const YAML::Exception& e, const std::string& section) const {
  throw std::invalid_argument(file_ + ":" + std::to_string(e.mark.line + 1) +
                              ": a value here has the wrong type (yaml-cpp: " + e.msg +
                              "); see README \"" + section + "\" for what each key takes");
}

std::string YamlReader::Join(const std::string& key, const std::string& name) {
  return key.empty() ? name : key + "." + name;
}

void YamlReader::ExpectMap(const YAML::Node& node, const std::string& key,
                           const std::set<std::string>& allowed) const {
  if (!node.IsMap()) Fail(node, key.empty() ? "(top level)" : key, "expected a mapping of keys");
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    if (!seen.insert(name).second) Fail(entry.first, Join(key, name), "is given twice; keep one");
    if (!allowed.count(name)) {
      std::string expected;
      for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
      Fail(entry.first, Join(key, name), "unknown key; expected one of " + expected);
    }
  }
}

YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& name,
                                const std::string& key) const {
  const YAML::Node value = map[name];
  if (!value.IsDefined()) Fail(map, Join(key, name), "missing; this key is required");
  if (value.IsNull()) {  // point at the key: a null value's mark is the next token's line
    for (const auto& entry : map) {
      if (entry.first.Scalar() == name) Fail(entry.first, Join(key, name), "has no value");
    }
  }
  return value;
}

double YamlReader::Number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) Fail(node, key, "expected a number");
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(node, key, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) Fail(node, key, "must be a finite number, got " + node.Scalar());
  return value;
}

double YamlReader::Positive(const YAML::Node& node, const std::string& key) const {
  const double value = Number(node, key);
  if (!(value > 0)) Fail(node, key, "must be positive, got " + node.Scalar());
  return value;
}

double YamlReader::NonNegative(const YAML::Node& node, const std::string& key) const {
  const double value = Number(node, key);
  if (!(value >= 0)) Fail(node, key, "must be ≥ 0, got " + node.Scalar());
  return value;
}

std::vector<double> YamlReader::Numbers(const YAML::Node& node, const std::string& key,
                                        size_t expected) const {
  if (!node.IsSequence()) {
    Fail(node, key, "expected a list of " + std::to_string(expected) + " numbers");
  }
  if (node.size() != expected) {
    Fail(node, key,
         "expected " + std::to_string(expected) + " numbers, got " + std::to_string(node.size()));
  }
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(Number(node[i], key + "[" + std::to_string(i) + "]"));
  }
  return values;
}

std::vector<double> YamlReader::PositiveList(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() == 0) Fail(node, key, "expected a non-empty list");
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(Positive(node[i], key + "[" + std::to_string(i) + "]"));
  }
  return values;
}

std::vector<std::string> YamlReader::StringList(const YAML::Node& node,
                                                const std::string& key) const {
  if (!node.IsSequence() || node.size() == 0) Fail(node, key, "expected a non-empty list");
  std::vector<std::string> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(String(node[i], key + "[" + std::to_string(i) + "]"));
  }
  return values;
}

Eigen::Vector3d YamlReader::Vector3(const YAML::Node& node, const std::string& key) const {
  const auto v = Numbers(node, key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d YamlReader::Sides(const YAML::Node& node, const std::string& key) const {
  const Eigen::Vector3d v = Vector3(node, key);
  if (!(v.minCoeff() > 0)) Fail(node, key, "every side must be positive");
  return v;
}

Eigen::Vector3d YamlReader::Direction(const YAML::Node& node, const std::string& key) const {
  const Eigen::Vector3d v = Vector3(node, key);
  if (std::abs(v.norm() - 1.0) > 1e-6) {
    std::ostringstream m;
    m << "must be a unit vector, got length " << v.norm();
    Fail(node, key, m.str());
  }
  return v;
}

std::uint64_t YamlReader::Seed(const YAML::Node& node, const std::string& key) const {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    Fail(node, key, "expected a whole number in [0, 2^64), got " + text);
  }
  try {
    return std::stoull(text);
  } catch (const std::exception&) {
    Fail(node, key, "expected a whole number in [0, 2^64), got " + text);
  }
}

std::string YamlReader::String(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) Fail(node, key, "expected a non-empty string");
  return node.Scalar();
}

long YamlReader::Integer(const YAML::Node& node, const std::string& key, long lo, long hi) const {
  const double value = Number(node, key);
  if (value != std::floor(value) || value < lo || value > hi) {
    Fail(node, key,
         "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
             "], got " + node.Scalar());
  }
  return static_cast<long>(value);
}

Eigen::Isometry3d YamlReader::Pose(const YAML::Node& node, const std::string& key) const {
  ExpectMap(node, key, {"xyz", "rpy", "quat_wxyz", "matrix"});
  PoseComponents components;
  if (node["xyz"]) components.xyz = Numbers(node["xyz"], key + ".xyz", 3);
  if (node["rpy"]) components.rpy = Numbers(node["rpy"], key + ".rpy", 3);
  if (node["quat_wxyz"]) components.quat_wxyz = Numbers(node["quat_wxyz"], key + ".quat_wxyz", 4);
  if (node["matrix"]) {
    const YAML::Node rows = node["matrix"];
    if (!rows.IsSequence() || rows.size() != 4) Fail(rows, key + ".matrix", "expected 4 rows");
    components.matrix.emplace();
    for (size_t r = 0; r < 4; ++r) {
      components.matrix->push_back(Numbers(rows[r], key + ".matrix[" + std::to_string(r) + "]", 4));
    }
  }
  try {
    return PoseFromComponents(components, key);
  } catch (const std::invalid_argument& e) {
    // The pose's own message starts with the key it was given, or with one of its entries
    // ("object.pose.xyz lies ..."); say that key once, as every other message does.
    const std::string message = e.what();
    if (message.rfind(key, 0) != 0) Fail(node, key, message);
    const size_t end = message.find(' ', key.size());
    const std::string entry = message.substr(0, end);
    Fail(node, entry, end == std::string::npos ? "" : message.substr(end + 1));
  }
}

std::string YamlReader::ExistingPath(const YAML::Node& node, const std::string& key,
                                     bool folder) const {
  const std::filesystem::path given = String(node, key);
  const std::filesystem::path resolved = given.is_absolute() ? given : directory_ / given;
  std::error_code ec;
  if (folder ? !std::filesystem::is_directory(resolved, ec)
             : !std::filesystem::is_regular_file(resolved, ec)) {
    std::string problem = "' does not exist";
    if (std::filesystem::exists(resolved, ec)) {
      problem = folder ? "' is not a folder" : "' is not a regular file";
    }
    Fail(node, key, (folder ? "folder '" : "file '") + resolved.string() + problem);
  }
  return resolved.string();
}

std::string YamlReader::ExistingFile(const YAML::Node& node, const std::string& key) const {
  return ExistingPath(node, key, false);
}

std::string YamlReader::ExistingFolder(const YAML::Node& node, const std::string& key) const {
  return ExistingPath(node, key, true);
}

}  // namespace placegrasp
