#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace placegrasp {

/// A rate over scenarios: its counts, point estimate and interval.
struct RateInterval {
  long hits = 0, total = 0;
  double rate = 0, low = 0, high = 0;  ///< NaN when total is 0
};

/// The scenario-clustered percentile bootstrap of a ratio of sums. `clusters` holds each
/// scenario's (hits, total). Each of `resamples` draws as many scenarios with replacement and
/// takes Σ hits / Σ total (a draw whose Σ total is 0 is drawn again); the interval is the
/// (1 − level)/2 and (1 + level)/2 quantiles of those ratios (the nearest-rank ones). Scenarios
/// are resampled whole because the grasps of one scenario share its scene, so they are not
/// independent. The same input and seed give the same interval.
/// @throws std::invalid_argument for resamples < 1, a level outside (0, 1), or a cluster with
/// hits > total or negative counts.
RateInterval ClusteredBootstrap(const std::vector<std::pair<long, long>>& clusters, int resamples,
                                std::uint64_t seed, double level = 0.95);

}  // namespace placegrasp
