#include "core/placement/placement_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace placegrasp {

std::vector<size_t> PlacementPermutation(const PlacingSet& set,
                                         const std::vector<Placement>& placements,
                                         PlacementOrder order) {
  std::vector<size_t> permutation(placements.size());
  std::iota(permutation.begin(), permutation.end(), size_t{0});
  if (order == PlacementOrder::kGrid || !set.parametrised()) return permutation;
  const Eigen::VectorXd lower = set.LowerBounds(), upper = set.UpperBounds();
  const Eigen::VectorXd theta_n =
      Eigen::VectorXd::Zero(set.dimension()).cwiseMax(lower).cwiseMin(upper);
  // A zero-width range contributes nothing (every sample sits on θ_N).
  const Eigen::VectorXd scale =
      (upper - lower).unaryExpr([](double width) { return width > 0 ? 1 / width : 0.0; });
  std::vector<double> distance(placements.size());
  for (size_t k = 0; k < placements.size(); ++k) {
    if (placements[k].theta.size() != set.dimension()) {
      throw std::invalid_argument("a placement's parameters do not match the placing set");
    }
    // Rounded, so that distances equal on the grid tie despite floating-point error.
    distance[k] =
        std::round((placements[k].theta - theta_n).cwiseProduct(scale).squaredNorm() * 1e12);
  }
  std::stable_sort(permutation.begin(), permutation.end(),
                   [&](size_t a, size_t b) { return distance[a] < distance[b]; });
  return permutation;
}

}  // namespace placegrasp
