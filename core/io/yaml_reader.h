#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace placegrasp {

/// Fields of a struct that a file gives as positive lengths, by key: one table serves reading,
/// writing and the list of allowed keys, so a new field is added in one place.
template <typename T>
using LengthFields = std::vector<std::pair<const char*, double T::*>>;

/// Reads the values of one YAML document: scene files, experiment configs and grasp files.
/// Every error is one sentence "FILE:LINE: KEY: what is wrong and what to do", KEY the path of
/// the key (`placing_set.factors[0].linear.step`); mappings are checked for unknown and repeated
/// keys (yaml-cpp would keep the first of two without a word).
class YamlReader {
 public:
  /// The document in `path`, read with paths relative to its folder; `kind` names it in errors,
  /// `format` the syntax its writers use (JSON is YAML, so JSON files are read too).
  /// @throws std::invalid_argument "KIND file 'PATH' does not exist or is not a file", or
  /// "PATH:LINE: not valid FORMAT: ..." for a parse error.
  YamlReader(const std::string& path, const std::string& kind, const std::string& format = "YAML");

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const;

  /// `node` is a mapping whose keys are all in `allowed`, each given once.
  void ExpectMap(const YAML::Node& node, const std::string& key,
                 const std::set<std::string>& allowed) const;
  /// map[name], which must be there and have a value.
  YAML::Node Required(const YAML::Node& map, const std::string& name, const std::string& key) const;

  double Number(const YAML::Node& node, const std::string& key) const;
  double Positive(const YAML::Node& node, const std::string& key) const;
  double NonNegative(const YAML::Node& node, const std::string& key) const;
  /// Exactly `expected` numbers.
  std::vector<double> Numbers(const YAML::Node& node, const std::string& key,
                              size_t expected) const;
  /// A non-empty list of numbers, each positive.
  std::vector<double> PositiveList(const YAML::Node& node, const std::string& key) const;
  /// A non-empty list of non-empty strings.
  std::vector<std::string> StringList(const YAML::Node& node, const std::string& key) const;
  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& key) const;
  /// Three positive numbers: the sides of a box.
  Eigen::Vector3d Sides(const YAML::Node& node, const std::string& key) const;
  /// A unit vector, as written: a direction of another length is an input error, not rescaled.
  Eigen::Vector3d Direction(const YAML::Node& node, const std::string& key) const;
  /// A 64-bit seed, read as an integer (doubles cannot hold every seed).
  std::uint64_t Seed(const YAML::Node& node, const std::string& key) const;
  std::string String(const YAML::Node& node, const std::string& key) const;
  /// A whole number in [lo, hi].
  long Integer(const YAML::Node& node, const std::string& key, long lo, long hi) const;
  /// A pose (DESIGN §2): {xyz, rpy} | {xyz, quat_wxyz} | {matrix}, with an orthonormal rotation.
  Eigen::Isometry3d Pose(const YAML::Node& node, const std::string& key) const;
  /// A path relative to the file's folder that must name an existing file; returns it resolved.
  std::string ExistingFile(const YAML::Node& node, const std::string& key) const;
  /// The same for a folder.
  std::string ExistingFolder(const YAML::Node& node, const std::string& key) const;

  /// Sets every field of the table that the mapping gives (each must be positive).
  template <typename T>
  void ReadLengths(const YAML::Node& node, const std::string& key, const LengthFields<T>& fields,
                   T* target) const {
    for (const auto& [name, member] : fields) {
      if (node[name]) target->*member = Positive(node[name], Join(key, name));
    }
  }

  /// `key.name`, or `name` at the top level.
  static std::string Join(const std::string& key, const std::string& name);

  /// Runs `read(reader)` and turns a yaml-cpp conversion error that escapes it (a value of a
  /// shape the readers did not foresee) into "FILE:LINE: a value here has the wrong type ...;
  /// see README "`section`" for what each key takes".
  template <typename Read>
  auto Guarded(const std::string& section, Read read) const {
    try {
      return read(*this);
    } catch (const YAML::Exception& e) {
      WrongType(e, section);
    }
  }

 private:
  [[noreturn]] void WrongType(const YAML::Exception& e, const std::string& section) const;
  std::string ExistingPath(const YAML::Node& node, const std::string& key, bool folder) const;

  std::string file_;
  std::filesystem::path directory_;
  YAML::Node root_;
};

/// The keys of a LengthFields table together with `others`, for ExpectMap.
template <typename T>
std::set<std::string> KeysOf(const LengthFields<T>& fields, std::set<std::string> others) {
  for (const auto& field : fields) others.insert(field.first);
  return others;
}

}  // namespace placegrasp
