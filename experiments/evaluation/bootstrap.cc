#include "experiments/evaluation/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace placegrasp {

RateInterval ClusteredBootstrap(const std::vector<std::pair<long, long>>& clusters, int resamples,
                                std::uint64_t seed, double level) {
  if (resamples < 1) throw std::invalid_argument("the bootstrap needs 1 resample or more");
  if (!(level > 0 && level < 1)) throw std::invalid_argument("the level must be in (0, 1)");
  RateInterval r;
  for (const auto& [hits, total] : clusters) {
    if (hits < 0 || total < hits) {
      throw std::invalid_argument("a scenario's hits must be between 0 and its total");
    }
    r.hits += hits, r.total += total;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (r.total == 0) {
    r.rate = r.low = r.high = nan;
    return r;
  }
  r.rate = static_cast<double>(r.hits) / r.total;
  std::mt19937_64 engine(seed);
  std::uniform_int_distribution<size_t> pick(0, clusters.size() - 1);
  std::vector<double> ratios;
  ratios.reserve(resamples);
  while (static_cast<int>(ratios.size()) < resamples) {
    long hits = 0, total = 0;
    for (size_t k = 0; k < clusters.size(); ++k) {
      const auto& [h, t] = clusters[pick(engine)];
      hits += h, total += t;
    }
    if (total > 0) ratios.push_back(static_cast<double>(hits) / total);
  }
  std::sort(ratios.begin(), ratios.end());
  const auto rank = [&](double q) {
    // Nearest rank ⌈q·R⌉; q = 0.025 is 0.025000000000000022 in floating point, hence the slack.
    const long k = static_cast<long>(std::ceil(q * resamples - 1e-9)) - 1;
    return ratios[std::clamp<long>(k, 0, resamples - 1)];
  };
  r.low = rank(0.5 * (1 - level));
  r.high = rank(0.5 * (1 + level));
  return r;
}

}  // namespace placegrasp
