#include "core/geometry/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace placegrasp {
namespace {

int Divisions(double length, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(length / spacing)));
}

}  // namespace

SurfaceSamples SampleSurface(const TriangleMesh& mesh, double spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing)) {
    throw std::invalid_argument("surface sample spacing must be a positive length, got " +
                                std::to_string(spacing));
  }
  if (mesh.empty()) throw std::invalid_argument("cannot sample the surface of an empty mesh");
  SurfaceSamples out;
  for (const Eigen::Vector3i& f : mesh.faces) {
    // Relabel so that AB is the longest edge and C the apex.
    Eigen::Vector3d v[3] = {mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]};
    int longest = 0;
    for (int e = 1; e < 3; ++e) {
      if ((v[(e + 1) % 3] - v[e]).norm() > (v[(longest + 1) % 3] - v[longest]).norm()) longest = e;
    }
    const Eigen::Vector3d a = v[longest], b = v[(longest + 1) % 3], c = v[(longest + 2) % 3];
    const double base = (b - a).norm();
    const Eigen::Vector3d along =
        base > 0 ? Eigen::Vector3d((b - a) / base) : Eigen::Vector3d::Zero();
    const double height = ((c - a) - (c - a).dot(along) * along).norm();
    const int rows = Divisions(height, spacing);
    double widest = 0;  // the largest spacing along a row that has a row above it
    for (int k = 0; k <= rows; ++k) {
      const double lambda = static_cast<double>(k) / rows;
      const Eigen::Vector3d p = a + lambda * (c - a), q = b + lambda * (c - b);
      const int m = Divisions((1 - lambda) * base, spacing);
      if (k < rows) widest = std::max(widest, (1 - lambda) * base / m);
      if (k == rows) {
        out.points.push_back(c);  // the apex, once
        break;
      }
      for (int i = 0; i <= m; ++i) out.points.push_back(p + (static_cast<double>(i) / m) * (q - p));
    }
    const double t = height / rows;
    out.covering_radius = std::max(out.covering_radius, std::sqrt(t * t + 0.25 * widest * widest));
  }
  return out;
}

}  // namespace placegrasp
