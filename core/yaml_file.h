#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace placegrasp {

/// The YAML document in `path`; `kind` names it in errors ("scene", "experiment").
/// @throws std::invalid_argument "KIND file 'PATH' does not exist or is not a file", or
/// "PATH:LINE: not valid YAML: ..." for a parse error.
YAML::Node LoadYamlFile(const std::string& path, const std::string& kind);

}  // namespace placegrasp
