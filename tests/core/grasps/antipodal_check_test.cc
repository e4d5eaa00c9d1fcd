#include "core/grasps/antipodal_check.h"

#include <gtest/gtest.h>

#include "core/geometry/procedural_meshes.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

// A gripper approaching straight down (z_G = −z_W) at `tcp`, closing along `closing` (unit,
// horizontal).
Eigen::Isometry3d TopDown(const Eigen::Vector3d& tcp, const Eigen::Vector3d& closing) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = -Eigen::Vector3d::UnitZ();
  X.linear() << closing.cross(z), closing, z;
  X.translation() = tcp;
  return X;
}

class AntipodalCheckTest : public ::testing::Test {
 protected:
  // A 3 cm × 3 cm × 10 cm block standing on z = 0.
  const TriangleMesh block_ = BoxMesh({0.03, 0.03, 0.1}).Transformed(test::Translation(0, 0, 0.05));
  const MeshSdf object_{block_, "block"};
  const GripperModel gripper_{GripperGeometry{}, 0.002};
};

TEST_F(AntipodalCheckTest, ParallelFacesAreAntipodal) {
  const auto r = CheckAntipodal(object_, gripper_, TopDown({0, 0, 0.09}, {0, 1, 0}), 0.036, {});
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.reason, "ok");
  EXPECT_NEAR(r.alignment, 1.0, 1e-9);
  EXPECT_NEAR(r.contact_plus_O.y(), 0.015, 1e-9);
  EXPECT_NEAR(r.contact_minus_O.y(), -0.015, 1e-9);
}

// Closing along the diagonal, the pads first touch the block's vertical edges, whose faces lie
// at 45° to the closing axis: outside a cone of atan(0.5) = 26.6°, inside one of atan(1.5).
TEST_F(AntipodalCheckTest, DiagonalClosingDependsOnFriction) {
  const Eigen::Isometry3d X = TopDown({0, 0, 0.09}, Eigen::Vector3d(1, 1, 0).normalized());
  const double width = 0.03 * std::sqrt(2.0) + 0.004;
  AntipodalCheckOptions options;
  EXPECT_EQ(CheckAntipodal(object_, gripper_, X, width, options).reason, "outside_friction_cone");
  options.friction = 1.5;
  EXPECT_TRUE(CheckAntipodal(object_, gripper_, X, width, options).ok);
}

TEST_F(AntipodalCheckTest, FingersInsideTheObjectPenetrate) {
  EXPECT_EQ(CheckAntipodal(object_, gripper_, TopDown({0, 0, 0.09}, {0, 1, 0}), 0.02, {}).reason,
            "penetrates");
}

TEST_F(AntipodalCheckTest, NothingBetweenTheFingersHasNoContacts) {
  EXPECT_EQ(CheckAntipodal(object_, gripper_, TopDown({0.1, 0, 0.09}, {0, 1, 0}), 0.036, {}).reason,
            "no_contacts");
}

TEST_F(AntipodalCheckTest, ValidatesOptions) {
  AntipodalCheckOptions options;
  options.sample_spacing = 0;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

TEST(SupportPlane, GraspsFromUnderTheTableReachBelowIt) {
  const TriangleMesh block = BoxMesh({0.03, 0.03, 0.1}).Transformed(test::Translation(0, 0, 0.05));
  const SupportPlane support = SupportUnder(block, test::Translation(0.2, 0, 0.3));
  EXPECT_NEAR(support.point.z(), 0.3, 1e-12);
  const GripperModel gripper(GripperGeometry{}, 0.004);
  // From above, high on the block: clear. The same grasp turned to approach upwards: below.
  const Eigen::Isometry3d above = TopDown({0.2, 0, 0.39}, {0, 1, 0});
  EXPECT_FALSE(ReachesBelowSupport(gripper, above, 0.036, support, 0.05));
  Eigen::Isometry3d below = above;
  below.linear() = above.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  below.translation().z() = 0.34;
  EXPECT_TRUE(ReachesBelowSupport(gripper, below, 0.036, support, 0.05));
  // A horizontal grasp: its palm, 3 cm along the vertical x_G, is what comes nearest the table.
  Eigen::Isometry3d side = Eigen::Isometry3d::Identity();
  side.linear() << Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(-1, 0, 0);
  side.translation() = Eigen::Vector3d(0.2, 0, 0.3 + 0.0149);
  EXPECT_TRUE(ReachesBelowSupport(gripper, side, 0.036, support, 0.0));
  side.translation().z() = 0.3 + 0.0151;
  EXPECT_FALSE(ReachesBelowSupport(gripper, side, 0.036, support, 0.0));
}

}  // namespace
}  // namespace placegrasp
