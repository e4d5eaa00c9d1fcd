#include "core/placement/grasp_motions.h"

#include <gtest/gtest.h>

namespace placegrasp {
namespace {

// Each motion starts and ends where DESIGN §9 says, for a tilted g0 and g_f.
TEST(GraspMotions, StartAndEndWhereTheTaskSays) {
  Eigen::Isometry3d g0 = Eigen::Isometry3d::Identity();
  g0.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  g0.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  Eigen::Isometry3d g_f = Eigen::Isometry3d::Identity();
  g_f.linear() = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  g_f.translation() = Eigen::Vector3d(0.4, 0.1, 0.2);
  MotionSettings motion;
  motion.approach = 0.12, motion.lift = 0.05, motion.place_leg = 0.07, motion.retreat = 0.09;
  motion.place_direction = Eigen::Vector3d(1, 0, -1).normalized();
  const GraspMotions m = MotionsOf(g0, g_f, motion);
  const auto near = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.matrix() - b.matrix()).norm() < 1e-12;
  };
  const Eigen::Vector3d z0 = g0.linear().col(2), zf = g_f.linear().col(2);
  EXPECT_TRUE(near(m.approach.At(1), g0));
  EXPECT_TRUE(m.approach.displacement_W.isApprox(0.12 * z0));  // along +z_G into g0
  EXPECT_TRUE(near(m.lift.At(0), g0));
  EXPECT_TRUE(m.lift.At(1).translation().isApprox(g0.translation() + Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_TRUE(near(m.place_leg.At(1), g_f));
  EXPECT_TRUE(m.place_leg.displacement_W.isApprox(0.07 * motion.place_direction));
  EXPECT_TRUE(near(m.retreat.At(0), g_f));
  EXPECT_TRUE(m.retreat.displacement_W.isApprox(-0.09 * zf));  // back along −z_G
  for (const GripperSegment* s : {&m.approach, &m.lift, &m.place_leg, &m.retreat}) {
    EXPECT_TRUE(s->At(0.5).linear().isApprox(s->start.linear()));  // translations only
  }
}

}  // namespace
}  // namespace placegrasp
