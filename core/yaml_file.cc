#include "core/yaml_file.h"

#include <filesystem>
#include <stdexcept>

namespace placegrasp {

YAML::Node LoadYamlFile(const std::string& path, const std::string& kind) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::invalid_argument(kind + " file '" + path + "' does not exist or is not a file");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) +
                                ": not valid YAML: " + e.msg);
  }
}

}  // namespace placegrasp
