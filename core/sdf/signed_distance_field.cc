#include "core/sdf/signed_distance_field.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <limits>

namespace placegrasp {

float FloatBelow(double value) {
  float f = static_cast<float>(value);
  if (static_cast<double>(f) > value)
    f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

void SignedDistanceField::SampleLattice(const GridLattice& lattice, double band,
                                        std::vector<float>* values,
                                        const ProgressCallback& progress) const {
  constexpr int kBlock = 8;
  values->resize(lattice.NodeCount());
  const long nodes = static_cast<long>(lattice.NodeCount());
  std::atomic<long> done{0};
  const Eigen::Vector3i blocks = (lattice.dims.array() + kBlock - 1) / kBlock;
  tbb::parallel_for(
      tbb::blocked_range2d<int>(0, blocks.z(), 0, blocks.y()),
      [&](const tbb::blocked_range2d<int>& r) {
        for (int bz = r.rows().begin(); bz < r.rows().end(); ++bz) {
          for (int by = r.cols().begin(); by < r.cols().end(); ++by) {
            for (int bx = 0; bx < blocks.x(); ++bx) {
              const Eigen::Vector3i lo = kBlock * Eigen::Vector3i(bx, by, bz);
              const Eigen::Vector3i hi = (lo.array() + kBlock).min(lattice.dims.array()) - 1;
              const Eigen::Vector3d a = lattice.Node(lo.x(), lo.y(), lo.z());
              const Eigen::Vector3d b = lattice.Node(hi.x(), hi.y(), hi.z());
              const Eigen::Vector3d centre = 0.5 * (a + b);
              const double radius = 0.5 * (b - a).norm();
              const double d_centre = Distance(centre);
              const bool far = std::abs(d_centre) > radius + band;
              for (int k = lo.z(); k <= hi.z(); ++k) {
                for (int j = lo.y(); j <= hi.y(); ++j) {
                  for (int i = lo.x(); i <= hi.x(); ++i) {
                    const Eigen::Vector3d node = lattice.Node(i, j, k);
                    const double value = far ? d_centre - (node - centre).norm() : Distance(node);
                    (*values)[lattice.Index(i, j, k)] = FloatBelow(value);
                  }
                }
              }
              if (progress) progress(done += (hi - lo + Eigen::Vector3i::Ones()).prod(), nodes);
            }
          }
        }
      });
}

}  // namespace placegrasp
