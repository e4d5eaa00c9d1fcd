#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sdf/mesh_sdf.h"
#include "core/sensing/depth_camera.h"

namespace placegrasp {

/// The depth noise of a simulated camera, scaled by one `level` (0: exact depth).
///
/// At level 1 the model is a structured-light camera of the paper's kind (Kinect-class, after
/// Nguyen, Izadi and Lovell 2012): Gaussian depth noise of σ(z) = 1.2 mm + 1.9 mm·(z − 0.4 m)²/m²,
/// pixels seen at more than 80° from the surface normal dropped (no depth), and depths rounded
/// to 1 mm. Level L multiplies σ by L and drops pixels beyond 90° − 10°·L (at least 45°); the
/// rounding stays 1 mm for every level > 0.
struct DepthNoise {
  double level = 1.0;
  std::uint64_t seed = 0;
  /// @throws std::invalid_argument when level is negative or not finite.
  void Validate() const;
  double Sigma(double depth) const;          ///< [m]
  double MaxIncidenceAngle() const;          ///< [rad]
  static constexpr double kQuantum = 0.001;  ///< depth rounding for level > 0 [m]
};

/// Applies `noise` to a rendered image, given per pixel the cosine of the incidence angle
/// (RenderDepth's `incidence`). Seeded per image by noise.seed and `stream`.
void ApplyDepthNoise(const DepthNoise& noise, const std::vector<float>& incidence,
                     std::uint64_t stream, DepthImage* image);

/// `count` cameras (640 × 480, 60° horizontal field of view) spread evenly in azimuth around
/// the box's centre, looking down at 45°, far enough that the box's bounding sphere fits the
/// image (the paper's cell: two cameras on opposite sides by default).
/// @throws std::invalid_argument for count < 1 or an empty box.
std::vector<std::pair<CameraIntrinsics, Eigen::Isometry3d>> SurroundingCameras(
    const Eigen::AlignedBox3d& box, int count);

/// Renders `scene` with noise; when `object` is given, the image's mask marks the pixels whose
/// first hit is on the object (the object must be part of `scene` for that to mean anything),
/// otherwise the mask is all zero.
DepthImage SimulateDepth(const MeshSdf& scene, const MeshSdf* object,
                         const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC,
                         const DepthNoise& noise, std::uint64_t stream);

}  // namespace placegrasp
