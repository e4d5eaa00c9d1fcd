#include "core/grasps/part_labels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace placegrasp {
namespace {

constexpr double kHandleMargin = 0.003;   // beyond the body radius [m]
constexpr double kRimFraction = 0.2;      // of the height, from the top
constexpr double kBottomFraction = 0.1;   // of the height, from the bottom
constexpr double kTopConeDegrees = 30.0;  // connector approach vs insertion axis

// The value below which `q` of the total weight lies.
double WeightedQuantile(std::vector<std::pair<double, double>> value_weight, double q) {
  if (value_weight.empty()) throw std::invalid_argument("the mug mesh has no body to measure");
  std::sort(value_weight.begin(), value_weight.end());
  double total = 0;
  for (const auto& vw : value_weight) total += vw.second;
  double running = 0;
  for (const auto& [value, weight] : value_weight) {
    running += weight;
    if (running >= q * total) return value;
  }
  return value_weight.back().first;
}

}  // namespace

MugFrame ProceduralMugFrame(const MugParameters& mug) {
  MugFrame frame;
  frame.height = mug.height;
  frame.body_radius = mug.radius;
  return frame;
}

MugFrame EstimateMugFrame(const TriangleMesh& mesh_O) {
  if (mesh_O.vertices.empty() || mesh_O.faces.empty()) {
    throw std::invalid_argument("cannot estimate the axis of an empty mug mesh");
  }
  double z_min = mesh_O.vertices[0].z(), z_max = z_min;
  for (const auto& v : mesh_O.vertices) {
    z_min = std::min(z_min, v.z()), z_max = std::max(z_max, v.z());
  }
  const double height = z_max - z_min;
  if (!(height > 0)) {
    throw std::invalid_argument("the mug mesh is flat along z; it must stand upright in its frame");
  }
  // Face centroids in the middle third, weighted by area: statistics of the surface, not of
  // how finely each part happens to be tessellated.
  std::vector<std::pair<Eigen::Vector3d, double>> middle;
  for (const auto& f : mesh_O.faces) {
    const Eigen::Vector3d &a = mesh_O.vertices[f[0]], &b = mesh_O.vertices[f[1]],
                          &c = mesh_O.vertices[f[2]];
    const Eigen::Vector3d centroid = (a + b + c) / 3;
    if (centroid.z() < z_min + height / 3 || centroid.z() > z_max - height / 3) continue;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (area > 0) middle.push_back({centroid, area});
  }
  if (middle.size() < 8) {
    throw std::invalid_argument("the mug mesh has too few faces to estimate its axis");
  }
  MugFrame frame;
  frame.height = height;
  frame.body_radius = std::numeric_limits<double>::infinity();
  // Twice: the second pass leaves out what the first found beyond the body (the handle), whose
  // area pulls the median towards it.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::pair<double, double>> xs, ys, radii;
    for (const auto& [p, area] : middle) {
      if ((p - frame.base).head<2>().norm() > frame.body_radius + kHandleMargin) continue;
      xs.push_back({p.x(), area}), ys.push_back({p.y(), area});
    }
    // First the median; then, with the handle left out, the middle of the body's extent,
    // which the handle's root (within the margin) cannot pull far.
    const auto centre = [&](const std::vector<std::pair<double, double>>& v) {
      return pass == 0 ? WeightedQuantile(v, 0.5)
                       : 0.5 * (WeightedQuantile(v, 0.01) + WeightedQuantile(v, 0.99));
    };
    const Eigen::Vector3d base(centre(xs), centre(ys), z_min);
    for (const auto& [p, area] : middle) {
      if ((p - frame.base).head<2>().norm() > frame.body_radius + kHandleMargin) continue;
      radii.push_back({(p - base).head<2>().norm(), area});
    }
    frame.base = base;
    frame.body_radius = WeightedQuantile(radii, 0.75);
  }
  return frame;
}

std::string MugPart(const MugFrame& mug, const Eigen::Vector3d& p_O) {
  const Eigen::Vector3d r = p_O - mug.base;
  const double along = r.dot(mug.axis);
  const double radial = (r - along * mug.axis).norm();
  if (radial > mug.body_radius + kHandleMargin) return "handle";
  if (along >= (1 - kRimFraction) * mug.height) return "rim";
  if (along <= kBottomFraction * mug.height) return "bottom";
  return "body";
}

std::string ConnectorPart(const Eigen::Vector3d& approach, const Eigen::Vector3d& insertion_axis) {
  const double cosine = approach.normalized().dot(insertion_axis.normalized());
  return cosine >= std::cos(kTopConeDegrees * M_PI / 180) ? "top" : "side";
}

}  // namespace placegrasp
