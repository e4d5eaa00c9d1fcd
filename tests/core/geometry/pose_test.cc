#include "core/geometry/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace placegrasp {
namespace {

TEST(RotationFromRpy, IsExtrinsicXyz) {
  const Eigen::Vector3d rpy(0.3, -0.7, 1.1);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(RotationFromRpy(rpy).isApprox(expected, 1e-15));
  // A pure yaw of 90° maps x to y.
  EXPECT_TRUE((RotationFromRpy({0, 0, M_PI / 2}) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-15));
}

TEST(CheckRigidTransform, RejectsNanAndNonOrthonormal) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  EXPECT_NO_THROW(CheckRigidTransform(pose, "p"));
  pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CheckRigidTransform(pose, "p"), std::invalid_argument);
  pose = Eigen::Isometry3d::Identity();
  pose.linear()(0, 0) = 1.001;
  try {
    CheckRigidTransform(pose, "the pose");
    FAIL() << "accepted a scaled rotation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the pose has a rotation that is not orthonormal"),
              std::string::npos)
        << e.what();
  }
  pose = Eigen::Isometry3d::Identity();
  pose.linear() = -pose.linear();  // a reflection: orthogonal but det = −1
  EXPECT_THROW(CheckRigidTransform(pose, "p"), std::invalid_argument);
}

TEST(PoseFromComponents, ReadsEveryForm) {
  PoseComponents rpy;
  rpy.xyz = std::vector<double>{1, 2, 3};
  rpy.rpy = std::vector<double>{0, 0, M_PI / 2};
  const Eigen::Isometry3d a = PoseFromComponents(rpy, "a");
  EXPECT_TRUE(a.translation().isApprox(Eigen::Vector3d(1, 2, 3)));

  PoseComponents quaternion;
  quaternion.xyz = std::vector<double>{1, 2, 3};
  quaternion.quat_wxyz = std::vector<double>{std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  EXPECT_TRUE(PoseFromComponents(quaternion, "b").isApprox(a, 1e-12));

  PoseComponents matrix;
  matrix.matrix.emplace();
  for (int r = 0; r < 4; ++r) {
    matrix.matrix->push_back(
        {a.matrix()(r, 0), a.matrix()(r, 1), a.matrix()(r, 2), a.matrix()(r, 3)});
  }
  EXPECT_TRUE(PoseFromComponents(matrix, "c").isApprox(a, 1e-15));
}

TEST(PoseFromComponents, RefusesToRepairInput) {
  PoseComponents unnormalised;
  unnormalised.quat_wxyz = std::vector<double>{1, 0, 0, 0.01};
  EXPECT_THROW(PoseFromComponents(unnormalised, "q"), std::invalid_argument);
  PoseComponents both;
  both.rpy = std::vector<double>{0, 0, 0};
  both.quat_wxyz = std::vector<double>{1, 0, 0, 0};
  EXPECT_THROW(PoseFromComponents(both, "q"), std::invalid_argument);
  PoseComponents short_xyz;
  short_xyz.xyz = std::vector<double>{1, 2};
  EXPECT_THROW(PoseFromComponents(short_xyz, "q"), std::invalid_argument);
  PoseComponents bad_row;
  bad_row.matrix =
      std::vector<std::vector<double>>{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 1, 1}};
  EXPECT_THROW(PoseFromComponents(bad_row, "q"), std::invalid_argument);
  PoseComponents degrees;  // a quarter turn written in degrees
  degrees.rpy = std::vector<double>{0, 0, 90};
  EXPECT_THROW(PoseFromComponents(degrees, "q"), std::invalid_argument);
  PoseComponents full_turn;  // radians up to a full turn either way are angles, not mistakes
  full_turn.rpy = std::vector<double>{-kMaxRpyAngle, 0, kMaxRpyAngle};
  EXPECT_TRUE(PoseFromComponents(full_turn, "q").linear().isIdentity(1e-12));
}

TEST(RotationAboutLine, KeepsTheLineFixed) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2).normalized(), point(0.3, -0.1, 0.5);
  const Eigen::Isometry3d motion = RotationAboutLine(axis, point, 0.8);
  EXPECT_TRUE((motion * (point + 0.7 * axis)).isApprox(point + 0.7 * axis, 1e-14));
  EXPECT_TRUE(IsRigidTransform(motion));
}

}  // namespace
}  // namespace placegrasp
