#include "core/sdf/distance_transform.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace placegrasp {
namespace {

// The transform is exact: squared distances between integer centres are integers, which floats
// hold exactly at these sizes.
TEST(SquaredDistanceTransform, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(3);
  for (const Eigen::Vector3i dims : {Eigen::Vector3i(7, 5, 4), Eigen::Vector3i(1, 9, 3),
                                     Eigen::Vector3i(12, 1, 1), Eigen::Vector3i(6, 6, 6)}) {
    for (const double density : {0.02, 0.2, 0.7}) {
      std::bernoulli_distribution seed(density);
      std::vector<std::uint8_t> seeds(dims.prod());
      for (auto& s : seeds) s = seed(rng);
      seeds[rng() % seeds.size()] = 1;  // at least one seed
      const std::vector<float> d = SquaredDistanceTransform(dims, seeds);
      for (int k = 0; k < dims.z(); ++k) {
        for (int j = 0; j < dims.y(); ++j) {
          for (int i = 0; i < dims.x(); ++i) {
            double best = std::numeric_limits<double>::infinity();
            for (int c = 0; c < dims.z(); ++c) {
              for (int b = 0; b < dims.y(); ++b) {
                for (int a = 0; a < dims.x(); ++a) {
                  if (!seeds[a + dims.x() * (b + dims.y() * c)]) continue;
                  best = std::min(
                      best, double((a - i) * (a - i) + (b - j) * (b - j) + (c - k) * (c - k)));
                }
              }
            }
            ASSERT_EQ(d[i + dims.x() * (j + dims.y() * k)], best)
                << i << " " << j << " " << k << " of " << dims.transpose();
          }
        }
      }
    }
  }
}

TEST(SquaredDistanceTransform, IsInfiniteWithoutSeedsAndRefusesAMismatchedGrid) {
  const std::vector<float> d = SquaredDistanceTransform({3, 2, 2}, std::vector<std::uint8_t>(12));
  for (float v : d) EXPECT_EQ(v, std::numeric_limits<float>::infinity());
  EXPECT_THROW(SquaredDistanceTransform({3, 2, 2}, std::vector<std::uint8_t>(11)),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
