#include "core/grasps/gripper.h"

#include <gtest/gtest.h>

#include <random>

#include "core/sdf/primitive_sdf.h"

namespace placegrasp {
namespace {

TEST(GripperGeometry, PresetsMatchTheMakersOpenings) {
  EXPECT_DOUBLE_EQ(GripperGeometry::FromPreset("franka_panda").max_opening, 0.08);
  EXPECT_DOUBLE_EQ(GripperGeometry::FromPreset("robotiq_2f85").max_opening, 0.085);
  for (const char* name : {"generic", "franka_panda", "robotiq_2f85"}) {
    EXPECT_NO_THROW(GripperGeometry::FromPreset(name).Validate()) << name;
  }
  EXPECT_THROW(GripperGeometry::FromPreset("ur5"), std::invalid_argument);
}

TEST(GripperGeometry, ValidateNamesTheField) {
  GripperGeometry g;
  g.finger_width = -0.01;
  try {
    g.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "gripper finger_width must be a positive length in metres, "
              "got -0.01");
  }
  g = GripperGeometry();
  g.palm_size.y() = 0.05;
  EXPECT_THROW(g.Validate(), std::invalid_argument);
}

TEST(GripperModel, BoxesFollowTheFrameConvention) {
  const GripperModel model(GripperGeometry{}, 0.004);
  const double w = 0.05;
  const auto boxes = model.Boxes(w);
  ASSERT_EQ(boxes.size(), 3u);
  const GripperGeometry& g = model.geometry();
  // Inner faces of the fingers at y = ±w/2, spanning z ∈ [−L/2, L/2]; the palm behind them.
  EXPECT_NEAR(boxes[0].X_GB.translation().y() - 0.5 * g.finger_thickness, 0.5 * w, 1e-15);
  EXPECT_NEAR(boxes[1].X_GB.translation().y() + 0.5 * g.finger_thickness, -0.5 * w, 1e-15);
  EXPECT_NEAR(boxes[0].X_GB.translation().z() + 0.5 * g.finger_length, 0.5 * g.finger_length,
              1e-15);
  EXPECT_NEAR(boxes[2].X_GB.translation().z() + 0.5 * g.palm_size.z(), -0.5 * g.finger_length,
              1e-15);
  EXPECT_THROW(model.Boxes(0.09), std::invalid_argument);
  EXPECT_THROW(model.Boxes(-0.01), std::invalid_argument);
}

// Every point of every box surface lies within the covering radius of some sample.
TEST(GripperModel, SamplesCoverTheSurfaceWithinTheCoveringRadius) {
  for (double spacing : {0.004, 0.0025}) {
    const GripperModel model(GripperGeometry::FromPreset("franka_panda"), spacing);
    const double w = 0.03;
    const auto samples = model.SurfaceSamples(w);
    EXPECT_LE(model.CoveringRadius(), spacing * std::sqrt(0.5) + 1e-15);
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (const GripperBox& box : model.Boxes(w)) {
      for (int s = 0; s < 500; ++s) {
        Eigen::Vector3d p_B(u(rng), u(rng), u(rng));
        const int axis = rng() % 3;
        p_B[axis] = (rng() % 2 ? 0.5 : -0.5);
        const Eigen::Vector3d p_G = box.X_GB * p_B.cwiseProduct(box.size);
        double nearest = 1e9;
        for (const auto& q : samples) nearest = std::min(nearest, (q - p_G).norm());
        ASSERT_LE(nearest, model.CoveringRadius() + 1e-12) << box.name;
      }
    }
  }
}

TEST(GripperModel, AnalyticDistanceAndBoundingSphereAgreeWithTheBoxes) {
  const GripperModel model(GripperGeometry::FromPreset("robotiq_2f85"), 0.004);
  const double w = 0.04;
  // The TCP is in the gap between the fingers: outside, w/2 from each pad.
  EXPECT_NEAR(model.Distance(Eigen::Vector3d::Zero(), w), 0.5 * w, 1e-15);
  const auto boxes = model.Boxes(w);
  EXPECT_NEAR(model.Distance(boxes[2].X_GB.translation(), w), -0.5 * boxes[2].size.minCoeff(),
              1e-15);
  // The sphere encloses the mesh at full opening.
  for (const auto& v : model.Mesh(model.geometry().max_opening).vertices) {
    EXPECT_LE((v - model.BoundingSphereCentre()).norm(), model.BoundingSphereRadius() + 1e-12);
  }
  EXPECT_EQ(model.Mesh(w).faces.size(), 36u);
}

TEST(GripperModel, SamplesStartAtTheFingertips) {
  const GripperModel model(GripperGeometry{}, 0.004);
  const auto samples = model.SurfaceSamples(0.05);
  EXPECT_DOUBLE_EQ(samples.front().z(), 0.5 * model.geometry().finger_length);
}

}  // namespace
}  // namespace placegrasp
