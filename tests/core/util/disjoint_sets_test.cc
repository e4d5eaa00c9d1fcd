#include "core/util/disjoint_sets.h"

#include <gtest/gtest.h>

namespace placegrasp {
namespace {

TEST(DisjointSets, StartsAsSingletons) {
  DisjointSets sets(3);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(sets.Find(i), i);
}

TEST(DisjointSets, JoinNamesTheUnionBySecondSet) {
  DisjointSets sets(5);
  sets.Join(0, 1);
  sets.Join(1, 2);  // {0, 1} into {2}
  sets.Join(4, 3);
  EXPECT_EQ(sets.Find(0), 2u);
  EXPECT_EQ(sets.Find(1), 2u);
  EXPECT_EQ(sets.Find(2), 2u);
  EXPECT_EQ(sets.Find(3), 3u);
  EXPECT_EQ(sets.Find(4), 3u);
}

TEST(DisjointSets, JoiningWithinOneSetChangesNothing) {
  DisjointSets sets(3);
  sets.Join(0, 1);
  sets.Join(1, 0);
  EXPECT_EQ(sets.Find(0), sets.Find(1));
  EXPECT_EQ(sets.Find(2), 2u);
}

}  // namespace
}  // namespace placegrasp
