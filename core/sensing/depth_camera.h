#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sdf/mesh_sdf.h"

namespace placegrasp {

/// Pinhole intrinsics in pixels. Pixel (u, v) has its centre at image coordinates (u, v), so
/// (cx, cy) is the principal point in those coordinates (OpenCV's convention).
struct CameraIntrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  /// @throws std::invalid_argument naming `what` for a non-positive size or focal length, or a
  /// non-finite value.
  void Validate(const std::string& what) const;
};

/// A rendered or sensed depth image. Camera frame C (OpenCV): +z the optical axis, +x right,
/// +y down. depth(u, v) is the z of the surface point in C [m], 0 where nothing was hit; the mask
/// is 1 exactly where depth > 0.
struct DepthImage {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  std::vector<float> depth;   ///< row-major, v * width + u
  std::vector<uint8_t> mask;  ///< row-major, 1 where the object is seen

  float Depth(int u, int v) const { return depth[static_cast<size_t>(v) * intrinsics.width + u]; }
  /// The ray direction of pixel (u, v) in C, scaled so that its z is 1.
  Eigen::Vector3d PixelRay(int u, int v) const;
  /// The world point seen at pixel (u, v). @pre Depth(u, v) > 0.
  Eigen::Vector3d BackProject(int u, int v) const;
};

/// Renders the depth of `mesh` (world frame) seen from a camera at X_WC by casting one ray per
/// pixel through the mesh's CGAL AABB tree (in parallel over rows). Hits beyond `max_range` [m]
/// are not kept. `incidence`, when given, receives per pixel the cosine between the ray and the
/// surface normal at the hit (0 where nothing was hit).
/// @throws std::invalid_argument for bad intrinsics, a non-rigid pose or a non-positive range.
DepthImage RenderDepth(const MeshSdf& mesh, const CameraIntrinsics& intrinsics,
                       const Eigen::Isometry3d& X_WC, double max_range = 10.0,
                       std::vector<float>* incidence = nullptr);

/// A camera pose at `eye` looking at `target`, with image "up" (−y_C) as close to `up` as the
/// view allows. @throws std::invalid_argument when eye == target or up is along the view.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up);

}  // namespace placegrasp
