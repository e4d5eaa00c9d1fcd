#include "core/placement/object_clearance.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/geometry/pose.h"
#include "core/geometry/procedural_meshes.h"
#include "core/placement/exact_clearance.h"
#include "core/sdf/environment.h"
#include "core/sdf/grid_sdf.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"
#include "test_utilities/certification_scenes.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

using test::Translation;

constexpr double kMargin = 0.002;

std::vector<EnvironmentPart> WithoutPart(std::vector<EnvironmentPart> parts,
                                         const std::string& name) {
  parts.erase(std::remove_if(parts.begin(), parts.end(),
                             [&](const EnvironmentPart& p) { return p.name == name; }),
              parts.end());
  return parts;
}

struct Stats {
  int clear = 0, refused = 0, violations = 0;
};

// The object check against exact geometry: `object` at random poses in `focus`, each moved along
// a random leg; every leg the check calls clear is traced with FCL's exact body distance (the
// next pose as far on as the exact distance beyond the margin allows, at least 0.2 mm), and no
// traced pose may come closer than the margin.
Stats Certify(const std::vector<EnvironmentPart>& parts, const Eigen::AlignedBox3d& focus,
              const TriangleMesh& object, int legs, int poses, unsigned seed) {
  const Environment environment(parts);
  const auto grid = GridSdf::Build(
      environment.field(),
      Eigen::AlignedBox3d(focus.min().array() - 0.2, focus.max().array() + 0.2), 0.002);
  const ExactClearance exact(parts);
  const ExactClearance::Body body(object, "object");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(0.0, 0.1), unit(-1, 1);
  Stats stats;
  for (int leg = 0; leg < legs; ++leg) {
    Eigen::Vector3d direction(unit(rng), unit(rng), unit(rng));
    const Eigen::Vector3d leg_W = length(rng) * direction.normalized();
    const ObjectClearanceChecker checker(grid, environment.representative_points(), object,
                                         {true, kMargin, 0.003, {}}, ClearanceMode::kConservative,
                                         leg_W);
    for (int i = 0; i < poses; ++i) {
      const Eigen::Isometry3d X_WOf = test::RandomPose(rng, focus);
      const ObjectClearance verdict = checker.Check(X_WOf);
      if (!verdict.clear) {
        ++stats.refused;
        continue;
      }
      ++stats.clear;
      EXPECT_GE(verdict.at_place, kMargin);
      const double total = leg_W.norm();
      for (double s = 0;;) {
        Eigen::Isometry3d X = X_WOf;
        X.translation() -= (total > 0 ? (total - s) / total : 0.0) * leg_W;
        const double d = exact.BodyDistance(body, X);
        if (d < kMargin) {
          ++stats.violations;
          ADD_FAILURE() << "called clear, exact distance " << d << " at x_f = " << FormatPose(X_WOf)
                        << " with leg " << leg_W.transpose();
          break;
        }
        if (s >= total) break;
        s = std::min(total, s + std::max(d - kMargin, 0.0002));
      }
    }
  }
  std::printf("%d clear, %d refused, %d violations\n", stats.clear, stats.refused,
              stats.violations);
  return stats;
}

TEST(ObjectClearance, CertifiedClearPlacementsAreExactlyClearOnThePrimitiveRack) {
  const Scene task = MugHangingTask();
  const Stats s = Certify(task.environment, test::AroundRack(task.environment), task.object.mesh_O,
                          12, 100, 17);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 100) << "too few clear placements: the test would be vacuous";
  EXPECT_GT(s.refused, 100) << "too few blocked placements: the test would be vacuous";
}

TEST(ObjectClearance, CertifiedClearPlacementsAreExactlyClearForTheRealMugOnTheNdfRack) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const test::TemporaryDirectory dir;
  const Scene scene = test::LoadRealMeshConfig(data, dir);
  const EnvironmentPart rack = test::NdfRackPart(data);
  const Stats s = Certify({rack}, test::AroundRack({rack}), scene.object.mesh_O, 6, 100, 18);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 50);
}

// The built-in task's nominal placement threads the peg 4 mm from the handle, so at a 5 mm
// margin: the peg excepted the mug clears, the peg included it does not; a box across the leg
// blocks the leg, not x_f.
TEST(ObjectClearance, ExceptsTheSupportAndBlocksALegThatCrossesAPart) {
  constexpr double kMargin = 0.005;
  const Scene task = MugHangingTask();
  const Eigen::Isometry3d X_WOf = task.placing_set.nominal();
  const Eigen::Vector3d leg_W = task.motion.place_leg * task.motion.place_direction;
  const auto check = [&](const std::vector<EnvironmentPart>& parts) {
    const Environment environment(parts);
    return ObjectClearanceChecker(environment.field(), environment.representative_points(),
                                  task.object.mesh_O, {true, kMargin, 0.002, {}},
                                  ClearanceMode::kConservative, leg_W)
        .Check(X_WOf);
  };
  const std::vector<EnvironmentPart> besides_peg = WithoutPart(task.environment, "rack_peg");
  const ObjectClearance excepted = check(besides_peg);
  EXPECT_TRUE(excepted.clear);
  EXPECT_GE(excepted.along_leg, kMargin);
  EXPECT_FALSE(check(task.environment).clear);

  // A 2 cm cube where the object's centre is halfway along the leg.
  const Eigen::Vector3d centre = X_WOf * task.object.mesh_O.Bounds().center() - 0.5 * leg_W;
  std::vector<EnvironmentPart> blocked = besides_peg;
  blocked.push_back(
      test::BoxPart("bar", {0.02, 0.02, 0.02}, Translation(centre.x(), centre.y(), centre.z())));
  const ObjectClearance crossing = check(blocked);
  EXPECT_FALSE(crossing.clear);
  EXPECT_GE(crossing.at_place, kMargin);
  EXPECT_LT(crossing.along_leg, kMargin);
}

// A small ball wholly inside the mug's base is far from every surface sample; only part (b),
// the ball's point inside the object, finds it.
TEST(ObjectClearance, FindsAnEnvironmentPieceInsideTheObject) {
  const TriangleMesh mug = MugMesh(MugParameters{});
  const MeshSdf solid(mug, "mug");
  Eigen::Vector3d inside = Eigen::Vector3d::Constant(1);
  const Eigen::AlignedBox3d box = mug.Bounds();
  for (double z = box.min().z(); z < box.max().z() && solid.Distance(inside) > -0.0025; z += 5e-4)
    inside = {box.center().x(), box.center().y(), z};
  ASSERT_LE(solid.Distance(inside), -0.0025) << "no point 2.5 mm deep in the mug";
  EnvironmentPart ball;
  ball.name = "ball", ball.shape = EnvironmentPart::Shape::kSphere, ball.radius = 0.0005;
  const Eigen::Isometry3d X_WO = Translation(0.3, -0.1, 0.2);
  ball.X_WP = Translation(0, 0, 0);
  ball.X_WP.translation() = X_WO * inside;
  const Environment environment({ball});
  const ObjectClearanceChecker checker(environment.field(), environment.representative_points(),
                                       mug, {true, 0.0005, 0.0005, {}},
                                       ClearanceMode::kConservative, Eigen::Vector3d::Zero());
  const ObjectClearance verdict = checker.Check(X_WO);
  EXPECT_FALSE(verdict.clear);
  EXPECT_EQ(verdict.at_place, -std::numeric_limits<double>::infinity());
}

TEST(ObjectClearance, RefusesBadSettings) {
  const Environment environment({test::BoxPart("box", {0.1, 0.1, 0.1}, Translation(0, 0, 0))});
  const auto make = [&](ObjectClearanceSettings settings) {
    return ObjectClearanceChecker(environment.field(), {}, BoxMesh({0.02, 0.02, 0.02}), settings,
                                  ClearanceMode::kConservative, Eigen::Vector3d::Zero());
  };
  EXPECT_THROW(make({true, -0.001, 0.002, {}}), InvalidField);
  EXPECT_THROW(make({true, 0.001, 0, {}}), InvalidField);
  EXPECT_THROW(make({true, 0.001, 0.002, {}}).Check(Translation(std::nan(""), 0, 0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
