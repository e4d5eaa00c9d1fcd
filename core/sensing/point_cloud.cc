#include "core/sensing/point_cloud.h"

#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/io/npy_array.h"
#include "core/util/input_file.h"

namespace placegrasp {
namespace {

// No robot cell spans 20 m; a cloud that does is in millimetres or centimetres.
constexpr double kMaxPlausibleExtent = 20.0;
constexpr double kUnitNormalTolerance = 1e-3;

PointCloud ReadNpyCloud(const std::string& path) {
  const NpyArray array = ReadNpy(path);
  if (array.shape.size() != 2 || (array.shape[1] != 3 && array.shape[1] != 6)) {
    std::ostringstream m;
    m << "point cloud '" << path << "' must be an N x 3 (points) or N x 6 (points, normals) array, "
      << "got shape (";
    for (size_t i = 0; i < array.shape.size(); ++i) m << (i ? ", " : "") << array.shape[i];
    throw std::invalid_argument(m.str() + ")");
  }
  const size_t n = array.shape[0], columns = array.shape[1];
  PointCloud cloud;
  for (size_t i = 0; i < n; ++i) {
    const double* row = array.values.data() + i * columns;
    cloud.points.emplace_back(row[0], row[1], row[2]);
    if (columns == 6) cloud.normals.emplace_back(row[3], row[4], row[5]);
  }
  return cloud;
}

PointCloud ReadPlyCloud(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene == nullptr) {
    throw std::invalid_argument("point cloud '" + path +
                                "' could not be read: " + importer.GetErrorString());
  }
  PointCloud cloud;
  bool all_normals = true;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) all_normals &= scene->mMeshes[m]->HasNormals();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      cloud.points.emplace_back(p.x, p.y, p.z);
      if (all_normals) {
        const aiVector3D& n = mesh->mNormals[v];
        cloud.normals.emplace_back(n.x, n.y, n.z);
      }
    }
  }
  return cloud;
}

}  // namespace

void PointCloud::Append(const PointCloud& other) {
  if (other.points.empty()) return;
  if (!points.empty() && has_normals() != other.has_normals()) {
    throw std::invalid_argument(
        "cannot merge point clouds with and without normals; give normals for all or none");
  }
  points.insert(points.end(), other.points.begin(), other.points.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
}

void ValidatePointCloud(const PointCloud& cloud, const std::string& what) {
  if (cloud.points.empty()) throw std::invalid_argument(what + " holds no points");
  if (cloud.has_normals() && cloud.normals.size() != cloud.points.size()) {
    throw std::invalid_argument(what + " has " + std::to_string(cloud.normals.size()) +
                                " normals for " + std::to_string(cloud.points.size()) + " points");
  }
  Eigen::AlignedBox3d box;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.points[i].allFinite()) {
      throw std::invalid_argument(what + " has a non-finite point (index " + std::to_string(i) +
                                  "); remove NaN and infinite points before loading");
    }
    if (cloud.has_normals() && !(std::abs(cloud.normals[i].norm() - 1.0) <= kUnitNormalTolerance)) {
      std::ostringstream m;
      m << what << " has a normal of length " << cloud.normals[i].norm() << " (index " << i
        << "); normals must be unit vectors";
      throw std::invalid_argument(m.str());
    }
    box.extend(cloud.points[i]);
  }
  const double extent = box.sizes().maxCoeff();
  if (extent > kMaxPlausibleExtent) {
    std::ostringstream m;
    m << what << " spans " << extent << " m, more than " << kMaxPlausibleExtent
      << " m; if it is in millimetres, give scale: 0.001";
    throw std::invalid_argument(m.str());
  }
}

PointCloud LoadPointCloud(const std::string& path, double scale) {
  RequireRegularFile(path, "point cloud");
  const std::string ext = LowerCaseExtension(path);
  if (ext != ".ply" && ext != ".npy") {
    throw std::invalid_argument("point cloud '" + path + "' is neither .ply nor .npy");
  }
  PointCloud cloud = ext == ".npy" ? ReadNpyCloud(path) : ReadPlyCloud(path);
  for (Eigen::Vector3d& p : cloud.points) p *= scale;
  ValidatePointCloud(cloud, "point cloud '" + path + "'");
  return cloud;
}

void WritePointCloudPly(const PointCloud& cloud, const std::string& path) {
  // assimp's exporter validates scenes as meshes and refuses faceless point sets, so the few
  // header lines are written here; assimp reads the file back (LoadPointCloud).
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << cloud.points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) out << "property float nx\nproperty float ny\nproperty float nz\n";
  out << "end_header\n";
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    float values[6];
    for (int a = 0; a < 3; ++a) values[a] = static_cast<float>(cloud.points[i][a]);
    if (cloud.has_normals()) {
      for (int a = 0; a < 3; ++a) values[3 + a] = static_cast<float>(cloud.normals[i][a]);
    }
    out.write(reinterpret_cast<const char*>(values), (cloud.has_normals() ? 6 : 3) * sizeof(float));
  }
  if (!out) throw std::runtime_error("could not write PLY file '" + path + "'");
}

}  // namespace placegrasp
