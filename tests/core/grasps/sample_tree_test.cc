#include "core/grasps/sample_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/placement/clearance.h"
#include "core/sdf/composite_sdf.h"
#include "core/sdf/environment.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

// Every node's ball holds its samples, children split its range, leaves are small.
void ExpectWellFormed(const SampleTree& tree, int leaf_size) {
  ASSERT_FALSE(tree.nodes().empty());
  EXPECT_EQ(tree.nodes()[0].begin, 0);
  EXPECT_EQ(tree.nodes()[0].end, static_cast<int>(tree.samples().size()));
  for (const SampleTree::Node& node : tree.nodes()) {
    for (int i = node.begin; i < node.end; ++i) {
      EXPECT_LE((tree.samples()[i] - node.centre).norm(), node.radius + 1e-12);
    }
    if (node.leaf()) {
      EXPECT_LE(node.end - node.begin, leaf_size);
      continue;
    }
    const SampleTree::Node &left = tree.nodes()[node.left], &right = tree.nodes()[node.right];
    EXPECT_EQ(left.begin, node.begin);
    EXPECT_EQ(left.end, right.begin);
    EXPECT_EQ(right.end, node.end);
  }
}

std::vector<Eigen::Vector3d> Sorted(std::vector<Eigen::Vector3d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return points;
}

TEST(SampleTree, BallsHoldTheirSamplesAndLeavesAreSmall) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Vector3d> points(1000);
  for (auto& p : points) p = Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng));
  const SampleTree tree(points, 8);
  ExpectWellFormed(tree, 8);
  EXPECT_EQ(Sorted(tree.samples()), Sorted(points));
  EXPECT_THROW(SampleTree(points, 0), std::invalid_argument);
}

TEST(SampleTree, JoinAndTranslateKeepTheTreeWellFormed) {
  std::vector<Eigen::Vector3d> a(50), b(30);
  for (int i = 0; i < 50; ++i) a[i] = Eigen::Vector3d(0.001 * i, 0, 0);
  for (int i = 0; i < 30; ++i) b[i] = Eigen::Vector3d(0, 0.002 * i, 0.05);
  const SampleTree ta(a, 4), tb(b, 4), empty;
  const Eigen::Isometry3d shift(Eigen::Translation3d(0.3, 0, 0));
  const SampleTree joined = SampleTree::Join({{&ta, Eigen::Isometry3d::Identity()}, {&tb, shift}});
  ExpectWellFormed(joined, 4);
  EXPECT_EQ(joined.samples().size(), 80u);
  for (int i = 50; i < 80; ++i) EXPECT_DOUBLE_EQ(joined.samples()[i].x(), 0.3);  // b, moved
  // Three parts, one empty: two joins, every part's samples moved by its own motion.
  const SampleTree three = SampleTree::Join({{&ta, shift},
                                             {&empty, shift},
                                             {&tb, Eigen::Isometry3d::Identity()},
                                             {&ta, shift.inverse()}});
  ExpectWellFormed(three, 4);
  ASSERT_EQ(three.samples().size(), 130u);
  for (int i = 0; i < 130; ++i) {
    const double x = three.samples()[i].x(), shift_x = i < 50 ? 0.3 : i < 80 ? 0.0 : -0.3;
    EXPECT_GE(x, shift_x - 1e-12) << i;
    EXPECT_LE(x, shift_x + 0.049 + 1e-12) << i;
  }
  EXPECT_EQ(
      SampleTree::Join({{&empty, shift}, {&ta, Eigen::Isometry3d::Identity()}}).samples().size(),
      50u);
  EXPECT_TRUE(SampleTree::Join({}).nodes().empty());
  // A turn keeps every ball around its samples (a linkage's finger turns as it opens).
  const Eigen::Isometry3d turn(Eigen::Translation3d(0, 0.01, 0) *
                               Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  ExpectWellFormed(SampleTree::Join({{&tb, turn}}), 4);
}

// The checker's tree at a width holds exactly the gripper's samples at that width, so bound H
// covers every surface point; and on a pose far from everything but inside the grid's reach,
// IsClear decides from a few node balls instead of every sample.
TEST(SampleTree, TheCheckersTreeHoldsTheGrippersSamplesAndSavesLookups) {
  const GripperModel gripper(GripperGeometry{}, 0.004);
  const Environment environment(
      {test::BoxPart("slab", {0.4, 0.4, 0.02}, test::Translation(0, 0, -0.01))});
  const ClearanceChecker checker(environment.field(), environment.representative_points(), gripper,
                                 ClearanceMode::kConservative, 0.005);
  for (double width : {0.0, 0.031, 0.08}) {
    const PreparedGripper prepared = checker.Prepare(width);
    ExpectWellFormed(prepared.tree, 8);
    const auto expected = Sorted(gripper.SurfaceSamples(width));
    const auto actual = Sorted(prepared.tree.samples());
    ASSERT_EQ(actual.size(), expected.size());
    for (size_t i = 0; i < actual.size(); ++i) EXPECT_TRUE(actual[i].isApprox(expected[i], 1e-12));
  }
  // Fingertips 1 cm above the slab, pointing down: the bounding sphere is not clear, but most
  // of the gripper is far from the slab.
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  X_WG.translation() = Eigen::Vector3d(0, 0, 0.035);
  const PreparedGripper prepared = checker.Prepare(0.04);
  long queries = 0;
  ASSERT_TRUE(checker.IsClear(prepared, X_WG, &queries));
  EXPECT_GE(checker.Clearance(prepared, X_WG), 0.005);
  EXPECT_LT(queries, static_cast<long>(prepared.tree.samples().size()) / 4);
}

}  // namespace
}  // namespace placegrasp
