#include "core/placement/segment_clearance.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/geometry/pose.h"
#include "core/sdf/environment.h"
#include "experiments/fixtures/default_tasks.h"
#include "test_utilities/certification_scenes.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

constexpr double kDSafe = 0.005;

struct SegmentStats {
  int segments = 0, clear = 0, refused = 0, violations = 0;
};

// Bound S of segment_clearance.h against exact geometry: every segment the check calls clear
// is traced with FCL's exact distance (the next pose as far on as the exact distance beyond
// d_safe allows, at least 0.2 mm), and no traced pose may come closer than d_safe.
SegmentStats Certify(const std::vector<EnvironmentPart>& parts, const Eigen::AlignedBox3d& focus,
                     int segments, unsigned seed) {
  const test::CertificationScene scene(parts, focus, 0.25, kDSafe);
  const GripperModel& gripper = scene.gripper;
  const ClearanceChecker& checker = scene.checker;
  const ExactClearance& exact = scene.exact;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> width(0.0, gripper.geometry().max_opening);
  std::uniform_real_distribution<double> length(0.02, 0.15), unit(-1, 1);
  SegmentStats stats;
  for (int i = 0; i < segments; ++i) {
    GripperSegment segment;
    segment.start = test::RandomPose(rng, focus);
    Eigen::Vector3d direction(unit(rng), unit(rng), unit(rng));
    if (direction.norm() < 1e-3) direction = Eigen::Vector3d::UnitZ();
    segment.displacement_W = length(rng) * direction.normalized();
    const double w = width(rng);
    const PreparedGripper prepared = checker.Prepare(w);
    ++stats.segments;
    const SegmentClearance result = CheckSegment(checker, prepared, segment);
    if (!result.clear) {
      ++stats.refused;
      EXPECT_GE(result.blocked_at, 0.0);
      EXPECT_LE(result.blocked_at, 1.0);
      continue;
    }
    ++stats.clear;
    const double total = segment.displacement_W.norm();
    for (double s = 0;;) {
      const double d = exact.Distance(gripper, w, segment.At(s / total));
      if (d < kDSafe) {
        ++stats.violations;
        ADD_FAILURE() << "segment called clear, exact distance " << d << " at u = " << s / total
                      << " from X_WG = " << FormatPose(segment.start) << " by "
                      << segment.displacement_W.transpose() << " at width " << w;
        break;
      }
      if (s >= total) break;
      s = std::min(total, s + std::max(d - kDSafe, 0.0002));
    }
  }
  return stats;
}

void Report(const char* scene, const SegmentStats& s) {
  std::printf("%s: %d segments, %d certified clear, %d refused, %d violations\n", scene, s.segments,
              s.clear, s.refused, s.violations);
}

TEST(SegmentClearance, CertifiedClearSegmentsAreExactlyClearOnThePrimitiveRack) {
  const auto parts = MugHangingTask().environment;
  const SegmentStats s = Certify(parts, test::AroundRack(parts), 5000, 31);
  Report("primitive rack", s);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 500) << "too few clear segments: the test would be vacuous";
  EXPECT_GT(s.refused, 500) << "too few blocked segments: the test would be vacuous";
}

TEST(SegmentClearance, CertifiedClearSegmentsAreExactlyClearOnTheTessellatedRack) {
  const auto parts = test::AsMeshParts(MugHangingTask().environment);
  const SegmentStats s = Certify(parts, test::AroundRack(MugHangingTask().environment), 2000, 32);
  Report("tessellated rack", s);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 300);
}

TEST(SegmentClearance, CertifiedClearSegmentsAreExactlyClearOnTheNdfRack) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const EnvironmentPart rack = test::NdfRackPart(data);
  const SegmentStats s = Certify({rack}, test::AroundRack({rack}), 3000, 33);
  Report("NDF rack mesh", s);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 300);
}

// A gripper moving straight through a wall is refused near where it comes within d_safe; the
// same motion stopped short of the wall is clear, with few poses far from it.
TEST(SegmentClearance, RefusesAMotionThroughAWallWhereItMeetsIt) {
  EnvironmentPart wall;
  wall.name = "wall";
  wall.shape = EnvironmentPart::Shape::kBox;
  wall.size = {0.02, 1.0, 1.0};
  wall.X_WP = test::Translation(0.5, 0, 0);  // faces at x = 0.49 and 0.51
  const Environment environment({wall});
  const GripperModel gripper(GripperGeometry::FromPreset("franka_panda"), 0.004);
  const ClearanceChecker checker(environment.field(), environment.representative_points(), gripper,
                                 ClearanceMode::kConservative, kDSafe);
  const PreparedGripper prepared = checker.Prepare(0.04);
  double reach = 0;  // the gripper's extent along +x from its TCP
  for (const Eigen::Vector3d& p : prepared.tree.samples()) reach = std::max(reach, p.x());
  GripperSegment through;
  through.displacement_W = Eigen::Vector3d(1.0, 0, 0);
  const SegmentClearance blocked = CheckSegment(checker, prepared, through);
  EXPECT_FALSE(blocked.clear);
  const double contact = 0.49 - reach;  // where the gripper would touch the wall
  EXPECT_LT(blocked.blocked_at, contact);
  EXPECT_GT(blocked.blocked_at, contact - kDSafe - 0.01);

  GripperSegment short_of = through;
  short_of.displacement_W.x() = contact - kDSafe - 0.02;
  const SegmentClearance clear = CheckSegment(checker, prepared, short_of);
  EXPECT_TRUE(clear.clear);
  EXPECT_GE(clear.clearance, kDSafe);
  // Far from the wall the whole gripper is certified over long stretches at once.
  EXPECT_LT(clear.queries, 2000) << "far from the wall the stretches should be long";
  EXPECT_THROW(CheckSegment(checker, prepared, through, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
