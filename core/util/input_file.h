#pragma once

#include <string>

namespace placegrasp {

/// @throws std::invalid_argument "<what> '<path>' does not exist or is not a file" unless `path`
/// names a regular file (a folder, a missing file or an unreadable parent all fail).
void RequireRegularFile(const std::string& path, const std::string& what);

/// `text` in lower case (ASCII letters only).
std::string LowerCase(std::string text);

/// `path`'s extension with its dot, in lower case: "scan.PLY" gives ".ply".
std::string LowerCaseExtension(const std::string& path);

}  // namespace placegrasp
