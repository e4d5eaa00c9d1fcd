#include "sim/piece_clusters.h"

#include <gtest/gtest.h>

#include <random>

namespace placegrasp {
namespace {

TEST(PieceClusters, EveryPieceOnceAndNoClusterOverItsSize) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-0.1, 0.1);
  for (int count : {0, 1, 16, 17, 681, 3765}) {
    std::vector<BoxPiece> pieces(count);
    for (BoxPiece& p : pieces) p = {{at(rng), at(rng), 0.1 * at(rng)}, {0.001, 0.001, 0.001}};
    const std::vector<std::vector<int>> clusters = ClusterPieces(pieces, 16);
    std::vector<int> seen(count, 0);
    for (const std::vector<int>& c : clusters) {
      EXPECT_FALSE(c.empty());
      EXPECT_LE(c.size(), 16u);
      for (int i : c) ++seen[i];
    }
    for (int i = 0; i < count; ++i) EXPECT_EQ(seen[i], 1) << "piece " << i << " of " << count;
    EXPECT_EQ(ClusterPieces(pieces, 16), clusters) << "not deterministic";
  }
  EXPECT_THROW(ClusterPieces({}, 0), std::invalid_argument);
}

// The clusters are spatial: a cluster's pieces span much less than the whole set.
TEST(PieceClusters, ClustersAreCompact) {
  std::vector<BoxPiece> pieces;
  for (int i = 0; i < 1000; ++i) pieces.push_back({{0.001 * i, 0, 0}, {0.001, 0.001, 0.001}});
  for (const std::vector<int>& c : ClusterPieces(pieces, 32)) {
    double lo = 1, hi = -1;
    for (int i : c)
      lo = std::min(lo, pieces[i].centre.x()), hi = std::max(hi, pieces[i].centre.x());
    EXPECT_LE(hi - lo, 0.032);
  }
}

}  // namespace
}  // namespace placegrasp
