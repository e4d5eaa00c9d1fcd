#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace placegrasp {

// Reading experiment configs: every error names the file, the line and the key.

/// @throws std::invalid_argument "PATH:LINE: KEY: WHAT".
[[noreturn]] void FailAt(const std::string& path, const YAML::Node& node, const std::string& key,
                         const std::string& what);

/// Every key of the mapping `root` must be in `known`.
void CheckKnownKeys(const std::string& path, const YAML::Node& root,
                    const std::vector<std::string>& known);

template <typename T>
std::vector<T> ReadList(const std::string& path, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() == 0) FailAt(path, node, key, "needs a non-empty list");
  std::vector<T> values;
  for (const YAML::Node& item : node) {
    try {
      values.push_back(item.as<T>());
    } catch (const YAML::Exception&) {
      FailAt(path, item, key, "has an entry of the wrong type");
    }
  }
  return values;
}

double ReadPositive(const std::string& path, const YAML::Node& node, const std::string& key);
/// A whole number in [lower, upper].
long ReadInteger(const std::string& path, const YAML::Node& node, const std::string& key,
                 long lower, long upper);

/// The current UTC time as ISO 8601, for manifests.
std::string UtcNow();

}  // namespace placegrasp
