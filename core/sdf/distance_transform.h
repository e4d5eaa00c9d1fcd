#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace placegrasp {

/// The exact squared Euclidean distance transform of a 3-D binary grid (Felzenszwalb and
/// Huttenlocher's lower envelope of parabolas, one pass per axis): for every voxel, the squared
/// distance, in voxel units, from its centre to the nearest centre of a voxel with seeds[i] != 0
/// (infinity when there is none). Voxels are indexed i + dims.x·(j + dims.y·k). Runs in
/// O(voxels), in parallel over lines.
/// @throws std::invalid_argument when seeds.size() does not match dims.
std::vector<float> SquaredDistanceTransform(const Eigen::Vector3i& dims,
                                            const std::vector<std::uint8_t>& seeds);

}  // namespace placegrasp
