#include "core/sensing/depth_camera.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

#include "core/geometry/pose.h"

namespace placegrasp {

void CameraIntrinsics::Validate(const std::string& what) const {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument(what + ": image size must be positive, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  }
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy)) {
    throw std::invalid_argument(what + ": focal lengths fx, fy must be positive pixels");
  }
  if (!std::isfinite(cx) || !std::isfinite(cy)) {
    throw std::invalid_argument(what + ": principal point cx, cy must be finite");
  }
}

Eigen::Vector3d DepthImage::PixelRay(int u, int v) const {
  return {(u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, 1.0};
}

Eigen::Vector3d DepthImage::BackProject(int u, int v) const {
  return X_WC * (static_cast<double>(Depth(u, v)) * PixelRay(u, v));
}

DepthImage RenderDepth(const MeshSdf& mesh, const CameraIntrinsics& intrinsics,
                       const Eigen::Isometry3d& X_WC, double max_range,
                       std::vector<float>* incidence) {
  intrinsics.Validate("camera intrinsics");
  CheckRigidTransform(X_WC, "camera pose");
  if (!(max_range > 0)) throw std::invalid_argument("the render range must be positive");
  DepthImage image;
  image.intrinsics = intrinsics;
  image.X_WC = X_WC;
  const size_t pixels = static_cast<size_t>(intrinsics.width) * intrinsics.height;
  image.depth.assign(pixels, 0.0f);
  image.mask.assign(pixels, 0);
  if (incidence) incidence->assign(pixels, 0.0f);
  tbb::parallel_for(0, intrinsics.height, [&](int v) {
    for (int u = 0; u < intrinsics.width; ++u) {
      const Eigen::Vector3d ray_C = image.PixelRay(u, v);
      const double norm = ray_C.norm();
      // A hit at distance t along the unit ray has depth z = t / |ray| (ray's z is 1).
      const Eigen::Vector3d direction_W = X_WC.linear() * (ray_C / norm);
      const auto hit = mesh.FirstHit(X_WC.translation(), direction_W, max_range * norm);
      if (!hit || hit->distance / norm > max_range) continue;
      const size_t i = static_cast<size_t>(v) * intrinsics.width + u;
      image.depth[i] = static_cast<float>(hit->distance / norm);
      image.mask[i] = 1;
      if (incidence) (*incidence)[i] = static_cast<float>(std::abs(hit->normal.dot(direction_W)));
    }
  });
  return image;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = target - eye;
  if (!(forward.norm() > 0)) throw std::invalid_argument("LookAt: eye and target coincide");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = z.cross(up);  // right = forward × up, since y_C points down
  if (!(x.norm() > 1e-9)) throw std::invalid_argument("LookAt: up is along the view direction");
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x.normalized();
  X_WC.linear().col(2) = z;
  X_WC.linear().col(1) = z.cross(X_WC.linear().col(0));
  X_WC.translation() = eye;
  return X_WC;
}

}  // namespace placegrasp
