#include <gtest/gtest.h>

#include "core/filter/filter_grasps.h"
#include "core/placement/discrete_search.h"
#include "core/sdf/environment.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

using test::BoxPart;
using test::Translation;

constexpr double kDSafe = 0.005, kWidth = 0.04;

// One grasp at the origin (z_G = world +z, so the approach rises into g0 from below and the
// retreat descends from g_f) of an object at the origin, decided with and without the motion
// checks (default lengths: approach 0.1, lift 0.05, place leg 0.05 down, retreat 0.1) against
// one box placed relative to the gripper's extent, so that g0 and every g_f clear it.
class MotionChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    const Environment empty({BoxPart("far", {0.01, 0.01, 0.01}, Translation(9, 9, 9))});
    const ClearanceChecker checker(empty.field(), {}, GripperModel(GripperGeometry{}, 0.004),
                                   ClearanceMode::kConservative, kDSafe);
    const PreparedGripper gripper = checker.Prepare(kWidth);
    for (const Eigen::Vector3d& p : gripper.tree.samples()) {
      low_ = std::min(low_, p.z());
      high_ = std::max(high_, p.z());
    }
    grasp_.width = kWidth, grasp_.quality = 1;
  }

  // A 0.4 × 0.4 m plate 4 mm thick whose nearer face is 2 cm from the gripper: below it
  // (`below`) or above it, around the point `at`.
  EnvironmentPart Plate(const Eigen::Vector3d& at, bool below) const {
    const double z = below ? at.z() + low_ - 0.022 : at.z() + high_ + 0.022;
    return BoxPart("plate", {0.4, 0.4, 0.004}, Translation(at.x(), at.y(), z));
  }

  FilterResult Decide(const std::vector<EnvironmentPart>& parts,
                      const std::vector<Eigen::Vector3d>& placements, bool motions) {
    environment_ = std::make_unique<Environment>(parts);
    checker_ = std::make_unique<ClearanceChecker>(
        environment_->field(), environment_->representative_points(),
        GripperModel(GripperGeometry{}, 0.004), ClearanceMode::kConservative, kDSafe);
    const MotionChecker motion_checker(*checker_, MotionSettings{});
    std::vector<Placement> sampled;
    for (const Eigen::Vector3d& t : placements) {
      sampled.push_back(
          {Eigen::VectorXd(), Translation(t.x(), t.y(), t.z()), static_cast<int>(sampled.size())});
    }
    return FilterGrasps({grasp_}, Eigen::Isometry3d::Identity(), *checker_, DiscreteSearch(sampled),
                        motions ? &motion_checker : nullptr);
  }

  double low_ = 0, high_ = 0;  // the gripper's extent along z_G at kWidth
  Grasp grasp_;
  std::unique_ptr<Environment> environment_;
  std::unique_ptr<ClearanceChecker> checker_;
};

const Eigen::Vector3d kPlace(0, 0.6, 0.5);

TEST_F(MotionChecks, AnApproachThroughAPlateIsRejectedThoughG0Clears) {
  const auto parts = {Plate(Eigen::Vector3d::Zero(), true)};
  const FilterResult two_pose = Decide(parts, {kPlace}, false);
  EXPECT_EQ(two_pose.decisions[0].verdict, GraspVerdict::kOk);
  const FilterResult r = Decide(parts, {kPlace}, true);
  const GraspDecision& d = r.decisions[0];
  EXPECT_GE(d.pick_clearance, kDSafe);
  EXPECT_EQ(d.verdict, GraspVerdict::kApproachCollision);
  ASSERT_TRUE(d.approach);
  EXPECT_FALSE(d.approach->clear);
  EXPECT_LT(d.approach->blocked_at, 1.0);  // the pregrasp end is blocked, g0's is not
  EXPECT_FALSE(d.searched);
  EXPECT_EQ(r.selected, -1);
}

TEST_F(MotionChecks, ALiftIntoAPlateAboveIsRejected) {
  const FilterResult r = Decide({Plate(Eigen::Vector3d::Zero(), false)}, {kPlace}, true);
  EXPECT_EQ(r.decisions[0].verdict, GraspVerdict::kLiftCollision);
  EXPECT_TRUE(r.decisions[0].approach->clear);
  EXPECT_FALSE(r.decisions[0].lift->clear);
}

// The place leg comes down onto g_f from 5 cm above: a bar 2 cm above the gripper at one
// placement blocks its leg, so the search goes on to the next placement; with no other, the
// grasp is rejected for its place leg.
TEST_F(MotionChecks, APlaceLegThroughABarMovesToTheNextPlacementOrRejects) {
  const auto parts = {Plate(kPlace, false)};
  const Eigen::Vector3d free_place = kPlace + Eigen::Vector3d(0.5, 0, 0);  // past the plate
  const FilterResult moved = Decide(parts, {kPlace, free_place}, true);
  const GraspDecision& d = moved.decisions[0];
  ASSERT_EQ(d.verdict, GraspVerdict::kOk);
  EXPECT_EQ(d.witness()->placement_index, 1);
  EXPECT_EQ(d.search.blocked_legs, 1);
  EXPECT_GE(d.witness()->place_leg_clearance, kDSafe);
  EXPECT_GE(d.witness()->retreat_clearance, kDSafe);

  const FilterResult rejected = Decide(parts, {kPlace}, true);
  EXPECT_EQ(rejected.decisions[0].verdict, GraspVerdict::kPlaceLegCollision);
  EXPECT_EQ(Decide(parts, {kPlace}, false).decisions[0].verdict, GraspVerdict::kOk);
}

TEST_F(MotionChecks, ARetreatIntoAPlateBelowIsRejected) {
  const FilterResult r = Decide({Plate(kPlace, true)}, {kPlace}, true);
  EXPECT_EQ(r.decisions[0].verdict, GraspVerdict::kRetreatCollision);
  EXPECT_EQ(r.decisions[0].search.blocked_legs, 0);
  EXPECT_EQ(r.decisions[0].search.blocked_retreats, 1);
}

}  // namespace
}  // namespace placegrasp
