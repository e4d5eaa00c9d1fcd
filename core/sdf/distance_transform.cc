#include "core/sdf/distance_transform.h"

#include <tbb/parallel_for.h>

#include <limits>
#include <stdexcept>

namespace placegrasp {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// One line of the transform in place: f[q] ← min_p (q − p)² + f[p] over the n samples read with
// `stride`. v, z and g are scratch of n, n + 1 and n entries.
void TransformLine(float* f, size_t stride, int n, std::vector<int>* v, std::vector<double>* z,
                   std::vector<float>* g) {
  for (int q = 0; q < n; ++q) (*g)[q] = f[q * stride];
  int k = -1;  // parabolas of the lower envelope: v[0..k], boundaries z[0..k+1]
  for (int q = 0; q < n; ++q) {
    if ((*g)[q] == kInfinity) continue;
    while (k >= 0) {
      const int p = (*v)[k];
      // Abscissa where the parabolas rooted at p and q meet.
      const double s = ((static_cast<double>((*g)[q]) + double(q) * q) -
                        (static_cast<double>((*g)[p]) + double(p) * p)) /
                       (2.0 * (q - p));
      if (s > (*z)[k]) {
        (*z)[k + 1] = s;
        break;
      }
      --k;
    }
    if (k < 0) (*z)[0] = -std::numeric_limits<double>::infinity();
    ++k;
    (*v)[k] = q;
    (*z)[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) return;  // no finite sample: the line stays infinite
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[j + 1] < q) ++j;
    const double d = q - (*v)[j];
    f[q * stride] = static_cast<float>(d * d + (*g)[(*v)[j]]);
  }
}

}  // namespace

std::vector<float> SquaredDistanceTransform(const Eigen::Vector3i& dims,
                                            const std::vector<std::uint8_t>& seeds) {
  const size_t nx = dims.x(), ny = dims.y(), nz = dims.z();
  if (dims.minCoeff() <= 0 || seeds.size() != nx * ny * nz) {
    throw std::invalid_argument("SquaredDistanceTransform: the seeds do not match the grid size");
  }
  std::vector<float> f(seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) f[i] = seeds[i] ? 0.0f : kInfinity;
  // Axis a's lines: `count` of them, each of n samples `stride` apart, starting at start(line).
  const auto pass = [&](int n, size_t stride, size_t count, auto start) {
    tbb::parallel_for(size_t{0}, count, [&](size_t line) {
      thread_local std::vector<int> v;
      thread_local std::vector<double> z;
      thread_local std::vector<float> g;
      v.resize(n), z.resize(n + 1), g.resize(n);
      TransformLine(f.data() + start(line), stride, n, &v, &z, &g);
    });
  };
  pass(dims.x(), 1, ny * nz, [&](size_t line) { return line * nx; });
  pass(dims.y(), nx, nx * nz, [&](size_t line) { return (line / nx) * nx * ny + line % nx; });
  pass(dims.z(), nx * ny, nx * ny, [&](size_t line) { return line; });
  return f;
}

}  // namespace placegrasp
