#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace placegrasp {

/// Points in world [m], with unit outward normals or none (then `normals` is empty).
struct PointCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;

  bool has_normals() const { return !normals.empty(); }
  /// Appends `other` (both or neither must have normals).
  void Append(const PointCloud& other);
};

/// Reads a cloud from PLY (through assimp; faces, if any, are ignored) or .npy (N×3 points or
/// N×6 points and normals, float32 or float64), scaled by `scale`, then validated.
/// @throws std::invalid_argument naming the file: unreadable, wrong shape, or the problems of
/// ValidatePointCloud.
PointCloud LoadPointCloud(const std::string& path, double scale = 1.0);

/// @throws std::invalid_argument naming `what` when the cloud is empty, a point or normal is not
/// finite, a normal is not of unit length (±1e-3), normals and points differ in number, or the
/// cloud spans more than 20 m (millimetres: give `scale: 0.001`).
void ValidatePointCloud(const PointCloud& cloud, const std::string& what);

/// Writes the cloud as binary little-endian PLY (float x y z, and nx ny nz when it has normals).
/// @throws std::runtime_error when the file cannot be written.
void WritePointCloudPly(const PointCloud& cloud, const std::string& path);

}  // namespace placegrasp
