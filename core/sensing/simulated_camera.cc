#include "core/sensing/simulated_camera.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace placegrasp {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kHorizontalFov = 60.0 * M_PI / 180.0;
constexpr double kElevation = 45.0 * M_PI / 180.0;
// A hit this close to the object's own first hit is the object.
constexpr double kSameHit = 1e-6;

}  // namespace

void DepthNoise::Validate() const {
  if (!(level >= 0) || !std::isfinite(level)) {
    throw std::invalid_argument(
        "the noise level must be ≥ 0 (0: exact depth, 1: a typical "
        "structured-light camera)");
  }
}

double DepthNoise::Sigma(double depth) const {
  const double offset = depth - 0.4;
  return level * (0.0012 + 0.0019 * offset * offset);
}

double DepthNoise::MaxIncidenceAngle() const {
  return std::max(45.0, 90.0 - 10.0 * level) * M_PI / 180.0;
}

void ApplyDepthNoise(const DepthNoise& noise, const std::vector<float>& incidence,
                     std::uint64_t stream, DepthImage* image) {
  noise.Validate();
  if (noise.level == 0) return;
  if (incidence.size() != image->depth.size()) {
    throw std::logic_error("ApplyDepthNoise: one incidence per pixel is needed");
  }
  std::mt19937_64 random(noise.seed * 0x9E3779B97F4A7C15ull + stream);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double min_cos = std::cos(noise.MaxIncidenceAngle());
  for (size_t i = 0; i < image->depth.size(); ++i) {
    const double z = image->depth[i];
    const double draw = gauss(random);  // drawn for every pixel, so streams stay aligned
    if (!(z > 0)) continue;
    double noisy = z + noise.Sigma(z) * draw;
    noisy = std::round(noisy / DepthNoise::kQuantum) * DepthNoise::kQuantum;
    if (incidence[i] < min_cos || !(noisy > 0)) noisy = 0;
    image->depth[i] = static_cast<float>(noisy);
    if (noisy == 0) image->mask[i] = 0;
  }
}

std::vector<std::pair<CameraIntrinsics, Eigen::Isometry3d>> SurroundingCameras(
    const Eigen::AlignedBox3d& box, int count) {
  if (count < 1) throw std::invalid_argument("at least one camera is needed");
  if (box.isEmpty()) throw std::invalid_argument("cannot aim cameras at an empty scene");
  CameraIntrinsics K;
  K.width = kWidth, K.height = kHeight;
  K.fx = K.fy = 0.5 * kWidth / std::tan(0.5 * kHorizontalFov);
  K.cx = 0.5 * (kWidth - 1), K.cy = 0.5 * (kHeight - 1);
  const double half_vertical = std::atan(0.5 * kHeight / K.fy);
  const Eigen::Vector3d centre = box.center();
  const double radius = 0.5 * box.sizes().norm();
  const double distance = radius / std::sin(half_vertical);
  std::vector<std::pair<CameraIntrinsics, Eigen::Isometry3d>> cameras;
  for (int c = 0; c < count; ++c) {
    const double azimuth = -0.5 * M_PI + 2.0 * M_PI * c / count;
    const Eigen::Vector3d eye =
        centre + distance * Eigen::Vector3d(std::cos(kElevation) * std::cos(azimuth),
                                            std::cos(kElevation) * std::sin(azimuth),
                                            std::sin(kElevation));
    cameras.emplace_back(K, LookAt(eye, centre, Eigen::Vector3d::UnitZ()));
  }
  return cameras;
}

DepthImage SimulateDepth(const MeshSdf& scene, const MeshSdf* object,
                         const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC,
                         const DepthNoise& noise, std::uint64_t stream) {
  noise.Validate();
  std::vector<float> incidence;
  DepthImage image = RenderDepth(scene, intrinsics, X_WC, 10.0, &incidence);
  if (object) {
    const DepthImage alone = RenderDepth(*object, intrinsics, X_WC);
    for (size_t i = 0; i < image.depth.size(); ++i) {
      image.mask[i] = alone.depth[i] > 0 && std::abs(alone.depth[i] - image.depth[i]) < kSameHit;
    }
  } else {
    std::fill(image.mask.begin(), image.mask.end(), 0);
  }
  ApplyDepthNoise(noise, incidence, stream, &image);
  return image;
}

}  // namespace placegrasp
