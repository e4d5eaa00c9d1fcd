#include "sim/piece_clusters.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace placegrasp {
namespace {

void Split(const std::vector<BoxPiece>& pieces, std::vector<int>::iterator begin,
           std::vector<int>::iterator end, int max_pieces, std::vector<std::vector<int>>& out) {
  if (end - begin <= max_pieces) {
    out.emplace_back(begin, end);
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (auto it = begin; it != end; ++it) {
    lo = lo.cwiseMin(pieces[*it].centre);
    hi = hi.cwiseMax(pieces[*it].centre);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto middle = begin + (end - begin) / 2;
  std::stable_sort(begin, end,
                   [&](int a, int b) { return pieces[a].centre[axis] < pieces[b].centre[axis]; });
  Split(pieces, begin, middle, max_pieces, out);
  Split(pieces, middle, end, max_pieces, out);
}

}  // namespace

std::vector<std::vector<int>> ClusterPieces(const std::vector<BoxPiece>& pieces, int max_pieces) {
  if (max_pieces < 1) throw std::invalid_argument("a cluster must hold at least one piece");
  std::vector<int> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::vector<int>> out;
  if (!pieces.empty()) Split(pieces, order.begin(), order.end(), max_pieces, out);
  return out;
}

int BalancedClusterSize(size_t pieces) {
  return std::max(16, static_cast<int>(std::ceil(std::sqrt(double(pieces)))));
}

}  // namespace placegrasp
