#include "core/util/input_file.h"

#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace placegrasp {

void RequireRegularFile(const std::string& path, const std::string& what) {
  std::error_code ec;  // an unreadable parent is reported as a missing file, not thrown
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::invalid_argument(what + " '" + path + "' does not exist or is not a file");
  }
}

std::string LowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string LowerCaseExtension(const std::string& path) {
  return LowerCase(std::filesystem::path(path).extension().string());
}

}  // namespace placegrasp
