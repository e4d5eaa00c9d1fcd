#pragma once

#include <string>

namespace placegrasp {

/// Refuses a PLY or STL file whose data does not match what its header declares. Assimp reads
/// such files without complaint: an ASCII PLY short of its declared faces gets faces made of
/// whatever it parsed last, and an ASCII STL cut anywhere silently loses the facets after the
/// cut. A PLY with data past its declared elements is refused too (assimp would drop it).
/// Other formats, and PLY headers this check does not understand, are left to assimp.
/// @throws std::invalid_argument naming `path`, what is missing or extra, and what to do.
void RequireCompleteMeshFile(const std::string& path);

}  // namespace placegrasp
