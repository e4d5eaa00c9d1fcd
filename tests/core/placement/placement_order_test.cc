#include "core/placement/placement_order.h"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

namespace placegrasp {
namespace {

PlacingFactor Factor(PlacingFactor::Kind kind, double lo, double hi, double step) {
  PlacingFactor f;
  f.kind = kind, f.axis = Eigen::Vector3d::UnitZ(), f.lower = lo, f.upper = hi, f.step = step;
  return f;
}

// 5 × 5 placements: a slide of [-0.02, 0.02] m by 0.01 (fastest) and a turn of [-0.4, 0.4] rad
// by 0.2, so one step is a quarter of either range.
PlacingSet Peg(double slide_lower = -0.02, double slide_upper = 0.02) {
  return PlacingSet::Parametrised(Eigen::Isometry3d::Identity(),
                                  {Factor(PlacingFactor::Kind::kLinear, slide_lower, slide_upper,
                                          (slide_upper - slide_lower) / 4),
                                   Factor(PlacingFactor::Kind::kRotation, -0.4, 0.4, 0.2)});
}

TEST(PlacementOrder, GridKeepsTheSamplingOrder) {
  const PlacingSet set = Peg();
  const std::vector<Placement> placements = set.Sample();
  std::vector<size_t> identity(placements.size());
  std::iota(identity.begin(), identity.end(), size_t{0});
  EXPECT_EQ(PlacementPermutation(set, placements, PlacementOrder::kGrid), identity);
}

// The nominal first, then its four neighbours one step away (a step in metres weighs as much as
// a step in radians: each is a quarter of its range) in grid order, then the diagonals.
TEST(PlacementOrder, NominalOutwardStartsAtTheNominalAndWeighsFactorsByTheirRanges) {
  const PlacingSet set = Peg();
  const std::vector<Placement> placements = set.Sample();
  const std::vector<size_t> order =
      PlacementPermutation(set, placements, PlacementOrder::kNominalOutward);
  ASSERT_EQ(order.size(), 25u);
  EXPECT_EQ(std::vector<size_t>(order.begin(), order.begin() + 9),
            (std::vector<size_t>{12, 7, 11, 13, 17, 6, 8, 16, 18}));
  EXPECT_EQ(order.back(), 24u);  // the last corner of four at the largest distance
  const Eigen::Vector2d first = placements[order.front()].theta;
  EXPECT_NEAR(first.norm(), 0, 1e-12);
}

// A range that excludes θ = 0 starts at the bound nearest it.
TEST(PlacementOrder, ANominalOutsideTheRangeStartsAtTheNearestBound) {
  const PlacingSet set = Peg(0.01, 0.05);
  const std::vector<Placement> placements = set.Sample();
  const std::vector<size_t> order =
      PlacementPermutation(set, placements, PlacementOrder::kNominalOutward);
  EXPECT_DOUBLE_EQ(placements[order[0]].theta[0], 0.01);
  EXPECT_DOUBLE_EQ(placements[order[0]].theta[1], 0);
}

TEST(PlacementOrder, APoseListKeepsItsOrderAndForeignPlacementsAreRefused) {
  const PlacingSet list = PlacingSet::Discrete(
      {Eigen::Isometry3d::Identity(), Eigen::Isometry3d(Eigen::Translation3d(0.1, 0, 0))});
  EXPECT_EQ(PlacementPermutation(list, list.Sample(), PlacementOrder::kNominalOutward),
            (std::vector<size_t>{0, 1}));
  EXPECT_THROW(PlacementPermutation(Peg(), list.Sample(), PlacementOrder::kNominalOutward),
               std::invalid_argument);
}

TEST(PlacementOrder, PermutedFollowsThePermutation) {
  EXPECT_EQ(Permuted(std::vector<char>{'a', 'b', 'c'}, {2, 0, 1}),
            (std::vector<char>{'c', 'a', 'b'}));
}

}  // namespace
}  // namespace placegrasp
