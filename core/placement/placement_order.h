#pragma once

#include <vector>

#include "core/placement/placing_set.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// The order in which the discrete search walks a sampled placing set, and so which clear
/// placement it returns as the witness x_f. `grid` is the paper's sampling order (the first
/// factor fastest), whose first placements are the set's lower corner. `nominal-outward` tries
/// the placements nearest the set's nominal pose first: under an error in the estimated set the
/// witness then keeps the most room to the set's edges, where a corner keeps the least.
enum class PlacementOrder { kGrid, kNominalOutward };
inline constexpr EnumName<PlacementOrder> kPlacementOrderNames[] = {
    {PlacementOrder::kGrid, "grid"}, {PlacementOrder::kNominalOutward, "nominal-outward"}};
inline const char* ToString(PlacementOrder order) { return NameOf(kPlacementOrderNames, order); }

/// The positions of `placements` (sampled from `set`) in `order`. Nominal-outward sorts by the
/// distance of θ from θ_N, the parameters nearest the nominal (θ = 0 clamped into the bounds),
/// each factor measured in units of its range, so metres and radians weigh alike; ties keep the
/// grid order. A list of poses keeps its own order (a learned model's ranking).
std::vector<size_t> PlacementPermutation(const PlacingSet& set,
                                         const std::vector<Placement>& placements,
                                         PlacementOrder order);

/// `items` in the order `permutation` gives (items[permutation[0]], ...).
template <typename T>
std::vector<T> Permuted(const std::vector<T>& items, const std::vector<size_t>& permutation) {
  std::vector<T> out;
  out.reserve(permutation.size());
  for (const size_t k : permutation) out.push_back(items.at(k));
  return out;
}

}  // namespace placegrasp
