#include "core/geometry/surface_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

// The largest distance from random points of the faces (and their corners, edge midpoints and
// centroids) to the nearest sample, by brute force.
double FarthestFromSamples(const TriangleMesh& mesh, const SurfaceSamples& samples, int points) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> face(0, static_cast<int>(mesh.faces.size()) - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto nearest = [&](const Eigen::Vector3d& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& s : samples.points) best = std::min(best, (s - p).squaredNorm());
    return std::sqrt(best);
  };
  double farthest = 0;
  for (int i = 0; i < points; ++i) {
    const Eigen::Vector3i& f = mesh.faces[face(rng)];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]],
                          &c = mesh.vertices[f[2]];
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(a + u * (b - a) + v * (c - a)), Eigen::Vector3d((a + b + c) / 3),
          Eigen::Vector3d((a + b) / 2), a}) {
      farthest = std::max(farthest, nearest(p));
    }
  }
  return farthest;
}

TEST(SampleSurface, EveryPointOfEveryFaceIsWithinTheCoveringRadius) {
  TriangleMesh sliver;  // a long thin face, as revolved profiles have
  sliver.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0.05, 0.001, 0.0002}};
  sliver.faces = {{0, 1, 2}};
  TriangleMesh obtuse;
  obtuse.vertices = {{0, 0, 0}, {0.03, 0, 0}, {0.012, 0.004, 0}};
  obtuse.faces = {{0, 1, 2}};
  const double spacing = 0.004;
  for (const TriangleMesh& mesh :
       {MugMesh(MugParameters{}, 24), BoxMesh({0.05, 0.02, 0.03}), sliver, obtuse}) {
    const SurfaceSamples samples = SampleSurface(mesh, spacing);
    EXPECT_LE(samples.covering_radius, spacing * std::sqrt(5.0) / 2 + 1e-12);
    EXPECT_LE(FarthestFromSamples(mesh, samples, 1500), samples.covering_radius + 1e-12)
        << mesh.faces.size() << " faces";
  }
  // Rows keep a sliver to a row of points: 0.1 m long at 4 mm gives 26 on its base.
  EXPECT_LT(SampleSurface(sliver, spacing).points.size(), 60u);
}

TEST(SampleSurface, RefusesABadSpacingOrAnEmptyMesh) {
  EXPECT_THROW(SampleSurface(BoxMesh({0.1, 0.1, 0.1}), 0), std::invalid_argument);
  EXPECT_THROW(SampleSurface(BoxMesh({0.1, 0.1, 0.1}), std::nan("")), std::invalid_argument);
  EXPECT_THROW(SampleSurface(TriangleMesh{}, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
