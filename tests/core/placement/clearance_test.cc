#include "core/placement/clearance.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/geometry/mesh_io.h"
#include "core/geometry/pose.h"
#include "core/geometry/procedural_meshes.h"
#include "core/placement/exact_clearance.h"
#include "core/sdf/composite_sdf.h"
#include "core/sdf/environment.h"
#include "core/sdf/grid_sdf.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"
#include "test_utilities/certification_scenes.h"
#include "test_utilities/gripper_urdfs.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

struct CertificationStats {
  int poses = 0, clear = 0, violations = 0;
  double tightest_margin = 1e9;  // min over "clear" poses of exact − d_safe
};

// DESIGN §3 / issue 2: in conservative mode, "clear by d_safe" ⇒ the exact (FCL) distance
// between gripper and environment ≥ d_safe. Poses: TCP uniform in the box around `focus`,
// uniformly random orientation and width.
CertificationStats Certify(
    const std::vector<EnvironmentPart>& parts, const Eigen::AlignedBox3d& focus, int poses,
    unsigned seed, const GripperGeometry& geometry = GripperGeometry::FromPreset("franka_panda")) {
  const double d_safe = 0.005;
  const test::CertificationScene scene(parts, focus, 0.12, d_safe, geometry);
  const GripperModel& gripper = scene.gripper;
  const ClearanceChecker& checker = scene.checker;
  const ExactClearance& exact = scene.exact;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> width(gripper.min_opening(),
                                               gripper.geometry().max_opening);
  CertificationStats stats;
  for (int i = 0; i < poses; ++i) {
    const Eigen::Isometry3d X_WG = test::RandomPose(rng, focus);
    const double w = width(rng);
    const PreparedGripper prepared = checker.Prepare(w);
    ++stats.poses;
    if (!checker.IsClear(prepared, X_WG)) continue;
    ++stats.clear;
    const double truth = exact.Distance(gripper, w, X_WG);
    stats.tightest_margin = std::min(stats.tightest_margin, truth - d_safe);
    if (truth < d_safe) {
      ++stats.violations;
      ADD_FAILURE() << "conservative clear but exact distance " << truth << " at width " << w
                    << ", X_WG = " << FormatPose(X_WG);
    }
    // The reported clearance is a lower bound of the truth.
    EXPECT_LE(checker.Clearance(prepared, X_WG), truth + 1e-9);
  }
  return stats;
}

TEST(CheckDSafe, AcceptsLengthsUpToAMetreInMetres) {
  EXPECT_NO_THROW(CheckDSafe(0));
  EXPECT_NO_THROW(CheckDSafe(kMaxDSafe));
  for (double wrong : {-0.001, 5.0, 1e308, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(CheckDSafe(wrong), InvalidField) << wrong;
  }
}

TEST(ClearanceChecker, ConservativeClearImpliesExactClearanceOnThePrimitiveRack) {
  const auto parts = MugHangingTask().environment;
  const CertificationStats s = Certify(parts, test::AroundRack(parts), 10000, 21);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 1000) << "too few clear poses: the test would be vacuous";
  RecordProperty("tightest_margin_m", std::to_string(s.tightest_margin));
  std::printf("primitive rack: %d poses, %d clear, tightest margin %.5f m\n", s.poses, s.clear,
              s.tightest_margin);
}

TEST(ClearanceChecker, ConservativeClearImpliesExactMeshToMeshClearance) {
  const auto parts = test::AsMeshParts(MugHangingTask().environment);
  const CertificationStats s =
      Certify(parts, test::AroundRack(MugHangingTask().environment), 10000, 22);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 1000);
  std::printf("tessellated rack: %d poses, %d clear, tightest margin %.5f m\n", s.poses, s.clear,
              s.tightest_margin);
}

TEST(ClearanceChecker, ConservativeClearImpliesExactClearanceOnTheNdfRack) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const EnvironmentPart rack = test::NdfRackPart(data);
  const CertificationStats s = Certify({rack}, test::AroundRack({rack}), 10000, 23);
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 1000);
  std::printf("NDF rack mesh: %d poses, %d clear, tightest margin %.5f m\n", s.poses, s.clear,
              s.tightest_margin);
}

// The same certificate for grippers of meshes, against FCL on their parts' triangles: a
// procedural one (a rounded palm and capsule fingers, as files) and the Panda hand's URDF over
// the shared franka_ros mesh.
TEST(ClearanceChecker, ConservativeClearImpliesExactClearanceForAMeshGripper) {
  test::TemporaryDirectory dir;
  WritePly(CylinderMesh(0.03, 0.1, 16), dir.File("palm.ply"));
  WritePly(CapsuleMesh(0.006, 0.04, 12), dir.File("finger.ply"));
  Eigen::Isometry3d palm(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()));
  palm.translation() = Eigen::Vector3d(0, 0, -0.055);
  const Eigen::Isometry3d left(Eigen::Translation3d(0, 0.006, 0)),
      right(Eigen::Translation3d(0, -0.006, 0));
  const auto mesh = std::make_shared<MeshGripper>(
      MeshListGripper({{dir.File("palm.ply"), palm, 1, GripperSide::kPalm},
                       {dir.File("finger.ply"), left, 1, GripperSide::kLeft},
                       {dir.File("finger.ply"), right, 1, GripperSide::kRight}},
                      0.08));
  const auto parts = MugHangingTask().environment;
  const CertificationStats s = Certify(parts, test::AroundRack(parts), 10000, 24,
                                       GripperGeometry::FromMeshes(mesh, std::nullopt, {}));
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 1000);
  std::printf("procedural mesh gripper: %d poses, %d clear, tightest margin %.5f m\n", s.poses,
              s.clear, s.tightest_margin);
}

TEST(ClearanceChecker, ConservativeClearImpliesExactClearanceForThePandaUrdf) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const UrdfGripperSpec spec = test::PandaUrdfSpec(data);
  const auto mesh = std::make_shared<MeshGripper>(ReadUrdfGripper(spec));
  const auto parts = MugHangingTask().environment;
  const CertificationStats s = Certify(parts, test::AroundRack(parts), 10000, 25,
                                       GripperGeometry::FromMeshes(mesh, spec, {}));
  EXPECT_EQ(s.violations, 0);
  EXPECT_GT(s.clear, 1000);
  std::printf("Panda URDF: %d poses, %d clear, tightest margin %.5f m\n", s.poses, s.clear,
              s.tightest_margin);
}

// DESIGN §3, third trap: a bolt wholly inside the palm is invisible to the gripper's surface
// samples (they are all far from it) but must still make the pose not clear.
TEST(ClearanceChecker, FindsAnEnvironmentPartHiddenInsideThePalm) {
  const GripperModel gripper(GripperGeometry::FromPreset("franka_panda"), 0.004);
  const auto boxes = gripper.Boxes(0.04);
  EnvironmentPart bolt;
  bolt.name = "bolt";
  bolt.shape = EnvironmentPart::Shape::kSphere;
  bolt.radius = 0.004;
  bolt.X_WP = test::Translation(0, 0, boxes[2].X_GB.translation().z());  // the palm's centre
  const Environment environment({bolt});
  for (ClearanceMode mode : {ClearanceMode::kConservative, ClearanceMode::kNominal}) {
    const ClearanceChecker checker(environment.field(), environment.representative_points(),
                                   gripper, mode, 0.005);
    const PreparedGripper prepared = checker.Prepare(0.04);
    double nearest_sample = 1e9;
    for (const auto& p : prepared.tree.samples()) {
      nearest_sample = std::min(nearest_sample, environment.field()->Distance(p));
    }
    ASSERT_GT(nearest_sample, 0.02);  // the samples alone would call this clear
    EXPECT_FALSE(checker.IsClear(prepared, Eigen::Isometry3d::Identity())) << ToString(mode);
    EXPECT_LT(checker.Clearance(prepared, Eigen::Isometry3d::Identity()), 0) << ToString(mode);
  }
  EXPECT_EQ(ExactClearance({bolt}).Distance(gripper, 0.04, Eigen::Isometry3d::Identity()), 0.0);
}

// The primitive rack on a 3 mm grid, with the default gripper sampled at 4 mm.
struct RackGrid {
  std::vector<EnvironmentPart> parts = MugHangingTask().environment;
  Environment environment{parts};
  GripperModel gripper{GripperGeometry{}, 0.004};
  std::shared_ptr<GridSdf> grid =
      GridSdf::Build(environment.field(), test::AroundRack(parts), 0.003);
  ClearanceChecker Checker(ClearanceMode mode) const {
    return ClearanceChecker(grid, environment.representative_points(), gripper, mode, 0.005);
  }
};

TEST(ClearanceChecker, ConservativeIsNeverLessCautiousThanNominal) {
  const RackGrid rack;
  const ClearanceChecker conservative = rack.Checker(ClearanceMode::kConservative);
  const ClearanceChecker nominal = rack.Checker(ClearanceMode::kNominal);
  std::mt19937 rng(24);
  const PreparedGripper prepared = conservative.Prepare(0.03);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Isometry3d X_WG = test::RandomPose(rng, test::AroundRack(rack.parts));
    const double c = conservative.Clearance(prepared, X_WG), n = nominal.Clearance(prepared, X_WG);
    EXPECT_LE(c, n + 1e-12);
    EXPECT_EQ(conservative.IsClear(prepared, X_WG), c >= 0.005);
    EXPECT_EQ(nominal.IsClear(prepared, X_WG), n >= 0.005);
  }
}

// Bound H by its definition, every node and sample visited: max(L(node), min over children), a
// leaf's max(L, min of its samples' bounds).
double BoundH(const ClearanceChecker& checker, const SampleTree& tree, int index,
              const Eigen::Isometry3d& X_WG) {
  const SampleTree::Node& node = tree.nodes()[index];
  double lowest = std::numeric_limits<double>::infinity();
  if (node.leaf()) {
    for (int i = node.begin; i < node.end; ++i) {
      lowest = std::min(lowest, checker.SampleBound(tree.samples()[i], X_WG));
    }
  } else {
    lowest =
        std::min(BoundH(checker, tree, node.left, X_WG), BoundH(checker, tree, node.right, X_WG));
  }
  return std::max(checker.NodeBound(node, X_WG), lowest);
}

// The pruned search (cutoffs passed down) returns bound H's exact value, not just a bound of it.
TEST(ClearanceChecker, ClearanceIsBoundHExactly) {
  const RackGrid rack;
  const ClearanceChecker checker = rack.Checker(ClearanceMode::kConservative);
  const GripperModel& gripper = rack.gripper;
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> width(gripper.min_opening(),
                                               gripper.geometry().max_opening);
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    const PreparedGripper prepared = checker.Prepare(width(rng));
    const Eigen::Isometry3d X_WG = test::RandomPose(rng, test::AroundRack(rack.parts));
    if (checker.EnvironmentInside(prepared, X_WG)) continue;
    const double sphere = rack.grid->LowerBound(X_WG * gripper.BoundingSphereCentre()) -
                          gripper.BoundingSphereRadius();
    EXPECT_EQ(checker.Clearance(prepared, X_WG),
              std::max(sphere, BoundH(checker, prepared.tree, 0, X_WG)))
        << "pose " << i;
    ++compared;
  }
  EXPECT_GT(compared, 200);
}

// A collision hint (clearance.h) changes the work, never the verdict: sweeps of neighbouring
// poses, as a grasp's placements are, decided with and without one. In conservative mode the
// colliding poses' queries shrink (on these random sweeps about half the total goes); nominal
// mode ignores hints.
TEST(ClearanceChecker, ACollisionHintChangesTheWorkNotTheVerdict) {
  const RackGrid rack;
  const GripperModel& gripper = rack.gripper;
  for (const ClearanceMode mode : {ClearanceMode::kConservative, ClearanceMode::kNominal}) {
    const ClearanceChecker checker = rack.Checker(mode);
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> width(gripper.min_opening(),
                                                 gripper.geometry().max_opening);
    long plain_queries = 0, hinted_queries = 0, colliding = 0, poses = 0;
    for (int sweep = 0; sweep < 40; ++sweep) {
      const PreparedGripper prepared = checker.Prepare(width(rng));
      Eigen::Isometry3d X_WG = test::RandomPose(rng, test::AroundRack(rack.parts));
      const Eigen::Vector3d step = 0.002 * Eigen::Vector3d::Random().normalized();
      CollisionHint hint;
      for (int k = 0; k < 50; ++k, ++poses) {
        X_WG.pretranslate(step);
        const bool plain = checker.IsClear(prepared, X_WG, &plain_queries);
        EXPECT_EQ(checker.IsClear(prepared, X_WG, &hinted_queries, &hint), plain)
            << ToString(mode) << " sweep " << sweep << " pose " << k;
        colliding += !plain;
      }
    }
    std::printf("%s: %ld poses, %ld colliding, %ld queries, %ld with a hint\n", ToString(mode),
                poses, colliding, plain_queries, hinted_queries);
    ASSERT_GT(colliding, poses / 4) << "too few colliding poses: the test would be vacuous";
    if (mode == ClearanceMode::kConservative) {
      EXPECT_LT(hinted_queries, 0.6 * plain_queries);
    } else {
      EXPECT_EQ(hinted_queries, plain_queries);
    }
  }
}

TEST(ClearanceChecker, RejectsNegativeDSafeAndUnknownModes) {
  const Environment environment(
      {test::BoxPart("b", {0.1, 0.1, 0.1}, Eigen::Isometry3d::Identity())});
  const GripperModel gripper(GripperGeometry{}, 0.004);
  EXPECT_THROW(ClearanceChecker(environment.field(), {}, gripper, ClearanceMode::kNominal, -0.001),
               std::invalid_argument);
  EXPECT_THROW(ClearanceModeFromString("exact"), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
