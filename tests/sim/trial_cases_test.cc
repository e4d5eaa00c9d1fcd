// Hand-made trials with known outcomes (issue: execute the task in physics): each case sets a
// grasp and a placement whose physical result is plain, and the trial must see it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "core/geometry/mesh_io.h"
#include "core/geometry/pose.h"
#include "core/geometry/procedural_meshes.h"
#include "experiments/fixtures/scene_building.h"
#include "sim/trial.h"
#include "test_utilities/gripper_urdfs.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

// A rim grasp opposite the handle, from above: the fingers straddle the wall at −x_O, closing
// along x_O, the TCP 7 mm above the rim (fingertips 20 mm into the mug).
Grasp RimGrasp(const SceneObject& object, const MugParameters& mug) {
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z_G = -Eigen::Vector3d::UnitZ(), y_G = Eigen::Vector3d::UnitX();
  X_OG.linear() << y_G.cross(z_G), y_G, z_G;
  X_OG.translation() = Eigen::Vector3d(-(mug.radius - 0.5 * mug.wall), 0, mug.height + 0.007);
  Grasp grasp;
  grasp.X_WG = object.X_WO0 * X_OG;
  grasp.width = 0.02;
  grasp.quality = 1;
  return grasp;
}

Scene MugOnTable() {
  Scene scene;
  const MugParameters mug;
  scene.object.procedural_mug = mug;
  scene.object.kind = ObjectKind::kMug;
  scene.object.mesh_O = MugMesh(mug);
  scene.object.X_WO0 = Translation(0.0, -0.15, 0.001);
  scene.gripper = GripperGeometry::FromPreset("franka_panda");
  scene.environment.push_back(Box("table", {0.9, 0.8, 0.04}, Translation(0.05, 0.0, -0.02)));
  return scene;
}

// A post with one horizontal peg along −x at 0.3 m; the mug hangs 8 cm out on it.
struct HangingCase {
  Scene scene;
  Eigen::Isometry3d x_f;
};
HangingCase Hanging() {
  HangingCase c{MugOnTable(), {}};
  const Eigen::Vector3d root(0.25, 0.1, 0.3), axis(-1, 0, 0);
  c.scene.environment.push_back(Cylinder("post", 0.012, 0.31, Translation(0.25, 0.1, 0.155)));
  c.scene.environment.push_back(
      Cylinder("peg", 0.006, 0.13, FrameWithZ(axis, root + 0.065 * axis)));
  // The peg through the middle of the handle's hole, 3 mm above where the mug comes to rest:
  // a robot threads the hole with room to spare and lets go.
  c.x_f = HangingPose(*c.scene.object.procedural_mug, root, axis, 0.006, 0.08);
  TaskSpec task;
  task.type = TaskSpec::Type::kHanging;
  task.support = {"peg", "post"};
  c.scene.task = task;
  c.scene.motion.place_direction = -axis;
  c.scene.motion.place_leg = 0.12;
  return c;
}

TEST(TrialCases, MugOnThePegHangs) {
  const HangingCase c = Hanging();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome outcome =
      RunTrial(c.scene, model, RimGrasp(c.scene.object, *c.scene.object.procedural_mug), c.x_f);
  EXPECT_TRUE(outcome.success) << ToString(outcome.stage) << ": " << outcome.reason;
}

TEST(TrialCases, MugTwoCentimetresBesideThePegFalls) {
  const HangingCase c = Hanging();
  const PhysicsModel model(c.scene, {});
  // 2 cm lower: the peg passes above the handle, not through it.
  Eigen::Isometry3d beside = c.x_f;
  beside.translation().z() -= 0.02;
  const TrialOutcome outcome =
      RunTrial(c.scene, model, RimGrasp(c.scene.object, *c.scene.object.procedural_mug), beside);
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.stage, TrialStage::kSettle) << outcome.reason;
  EXPECT_NE(outcome.reason.find("fell"), std::string::npos) << outcome.reason;
}

}  // namespace
}  // namespace placegrasp

namespace placegrasp {
namespace {

TEST(TrialCases, ApproachThroughThePegFailsAtApproach) {
  HangingCase c = Hanging();
  // The mug stands under the peg, its handle away from the post; a rim grasp from above comes
  // down through the peg.
  c.scene.object.X_WO0 = YawAt(M_PI, {0.15 - 0.038, 0.1, 0.001});
  c.x_f = c.scene.object.X_WO0;  // never reached
  c.scene.motion.approach = 0.25;
  const PhysicsModel model(c.scene, {});
  const TrialOutcome outcome =
      RunTrial(c.scene, model, RimGrasp(c.scene.object, *c.scene.object.procedural_mug), c.x_f);
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.stage, TrialStage::kApproach)
      << ToString(outcome.stage) << ": " << outcome.reason;
  EXPECT_EQ(outcome.reason.rfind("the gripper hits p", 0), 0u) << outcome.reason;  // peg or post
}

// A shelf compartment open towards −x (floor top at 0.15 m, 0.22 deep from x = 0.2, 0.2 wide and
// tall); the mug lies in it on its side, opening to the front 2 cm inside, handle up.
struct PlacingCase {
  Scene scene;
  Eigen::Isometry3d x_f;
};
PlacingCase Placing() {
  PlacingCase c{MugOnTable(), {}};
  const double front = 0.2, depth = 0.22, width = 0.2, height = 0.2, floor = 0.15, board = 0.015;
  const double mid_x = front + 0.5 * depth, mid_z = floor + 0.5 * height;
  c.scene.environment.push_back(Box("shelf_floor", {depth, width + 2 * board, board},
                                    Translation(mid_x, 0, floor - 0.5 * board)));
  c.scene.environment.push_back(Box("shelf_top", {depth, width + 2 * board, board},
                                    Translation(mid_x, 0, floor + height + 0.5 * board)));
  c.scene.environment.push_back(Box("shelf_back", {board, width, height},
                                    Translation(front + depth + 0.5 * board, 0, mid_z)));
  for (int side = -1; side <= 1; side += 2) {
    c.scene.environment.push_back(
        Box(side < 0 ? "shelf_right" : "shelf_left", {depth, board, height},
            Translation(mid_x, side * (0.5 * width + 0.5 * board), mid_z)));
  }
  // Also a plinth under the floor, so the shelf stands on the table.
  c.scene.environment.push_back(Box("shelf_plinth", {depth, width, floor - board},
                                    Translation(mid_x, 0, 0.5 * (floor - board))));
  const MugParameters& mug = *c.scene.object.procedural_mug;
  c.x_f = Eigen::Isometry3d::Identity();
  c.x_f.linear() << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX();
  c.x_f.translation() = Eigen::Vector3d(front + 0.02 + mug.height, 0, floor + mug.radius + 0.002);
  TaskSpec task;
  task.type = TaskSpec::Type::kPlacing;
  task.region_size = {depth, width, height};
  task.region_pose = Translation(mid_x, 0, mid_z);
  c.scene.task = task;
  c.scene.motion.place_direction = Eigen::Vector3d::UnitX();
  c.scene.motion.place_leg = 0.14;
  return c;
}

// The rim grasp turned 90° about the mug's axis: at the side, where the lying mug leaves room.
Grasp SideRimGrasp(const SceneObject& object, const MugParameters& mug) {
  Grasp grasp = RimGrasp(object, mug);
  const Eigen::Isometry3d X_OG = object.X_WO0.inverse() * grasp.X_WG;
  grasp.X_WG = object.X_WO0 * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * X_OG;
  return grasp;
}

TEST(TrialCases, MugSlidIntoAFreeCompartmentStays) {
  const PlacingCase c = Placing();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome outcome =
      RunTrial(c.scene, model, SideRimGrasp(c.scene.object, *c.scene.object.procedural_mug), c.x_f);
  EXPECT_TRUE(outcome.success) << ToString(outcome.stage) << ": " << outcome.reason;
}

TEST(TrialCases, MugReleasedHalfOutsideTipsOut) {
  const PlacingCase c = Placing();
  const PhysicsModel model(c.scene, {});
  Eigen::Isometry3d half_out = c.x_f;
  half_out.translation().x() -= 0.09;  // its centre of mass beyond the floor's front edge
  const TrialOutcome outcome = RunTrial(
      c.scene, model, SideRimGrasp(c.scene.object, *c.scene.object.procedural_mug), half_out);
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.stage, TrialStage::kSettle)
      << ToString(outcome.stage) << ": " << outcome.reason;
  EXPECT_NE(outcome.reason.find("outside the region"), std::string::npos) << outcome.reason;
}

// A square socket for the procedural plug's 8 mm prong: a 9 mm hole through a collar 10 mm tall
// and 30 mm wide, its top inner edges bevelled at 45° over 1 mm (a box turned 45° under each
// edge, so the collar's top stays flat beyond the bevel), standing on the table at X_WS.
constexpr double kHole = 0.009, kCollar = 0.010, kBevel = 0.001, kOuter = 0.03;
void AddSocket(const std::string& name, const Eigen::Isometry3d& X_WS, Scene* scene) {
  const double inner = 0.5 * kHole, outer = 0.5 * kOuter;
  const double bevel_side = kBevel * std::sqrt(2.0);
  for (int s = -1; s <= 1; s += 2) {
    for (int across = 0; across < 2; ++across) {
      // In the wall's frame: u across the wall (outwards), v along it, z up.
      const auto wall = [&](const std::string& piece, double u0, double u1, double z1) {
        const double u = s * 0.5 * (u0 + u1), along = across ? 2 * outer : kHole;
        const Eigen::Vector3d size =
            across ? Eigen::Vector3d(along, u1 - u0, z1) : Eigen::Vector3d(u1 - u0, along, z1);
        const Eigen::Isometry3d at =
            across ? Translation(0, u, 0.5 * z1) : Translation(u, 0, 0.5 * z1);
        scene->environment.push_back(
            Box(name + piece + std::to_string(s) + std::to_string(across), size, X_WS * at));
      };
      wall("_wall", inner + kBevel, outer, kCollar);
      wall("_foot", inner, inner + kBevel, kCollar - kBevel);
      const double u = s * (inner + kBevel);
      Eigen::Isometry3d edge = X_WS * (across ? Translation(0, u, kCollar - kBevel)
                                              : Translation(u, 0, kCollar - kBevel));
      edge.linear() = edge.linear() * Eigen::AngleAxisd(M_PI / 4, across ? Eigen::Vector3d::UnitX()
                                                                         : Eigen::Vector3d::UnitY())
                                          .toRotationMatrix();
      const Eigen::Vector3d size = across ? Eigen::Vector3d(kHole, bevel_side, bevel_side)
                                          : Eigen::Vector3d(bevel_side, kHole, bevel_side);
      scene->environment.push_back(
          Box(name + "_bevel" + std::to_string(s) + std::to_string(across), size, edge));
    }
  }
}

struct InsertionCase {
  Scene scene;
  Eigen::Isometry3d x_f;
  Grasp grasp;
};
InsertionCase Insertion() {
  InsertionCase c;
  Scene& scene = c.scene;
  const ConnectorParameters plug;
  scene.object.kind = ObjectKind::kConnector;
  scene.object.mesh_O = ConnectorMesh(plug);
  scene.gripper = GripperGeometry::FromPreset("franka_panda");
  scene.environment.push_back(Box("table", {0.9, 0.8, 0.04}, Translation(0.05, 0.0, -0.02)));
  AddSocket("holder", Translation(0.0, -0.15, 0.0), &scene);
  AddSocket("socket", Translation(0.2, 0.1, 0.0), &scene);
  // Standing in the holder, the body on the lead-in's top edges, the tip just above the table.
  scene.object.X_WO0 = Translation(0.0, -0.15, 0.0005);
  c.x_f = Translation(0.2, 0.1, 0.0005);
  TaskSpec task;
  task.type = TaskSpec::Type::kInsertion;
  task.entry = Eigen::Vector3d(0.2, 0.1, kCollar);
  task.axis = -Eigen::Vector3d::UnitZ();
  task.depth = 0.008;
  task.tolerance = 0.001;
  scene.task = task;
  scene.motion.place_direction = -Eigen::Vector3d::UnitZ();
  // The body's sides from above, closing along x_O, the fingertips 3 mm above its bottom.
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z_G = -Eigen::Vector3d::UnitZ(), y_G = Eigen::Vector3d::UnitX();
  X_OG.linear() << y_G.cross(z_G), y_G, z_G;
  X_OG.translation() = Eigen::Vector3d(0, 0, plug.prong_length + 0.003 + 0.027);
  c.grasp.X_WG = scene.object.X_WO0 * X_OG;
  c.grasp.width = plug.body_width + 0.01;
  return c;
}

TEST(TrialCases, AlignedPlugInserts) {
  const InsertionCase c = Insertion();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome outcome = RunTrial(c.scene, model, c.grasp, c.x_f);
  EXPECT_TRUE(outcome.success) << ToString(outcome.stage) << ": " << outcome.reason;
}

TEST(TrialCases, PlugASubMillimetreOffIsGuidedIn) {
  const InsertionCase c = Insertion();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome outcome = RunTrial(c.scene, model, c.grasp, Translation(0.0008, 0, 0) * c.x_f);
  EXPECT_TRUE(outcome.success) << ToString(outcome.stage) << ": " << outcome.reason;
}

TEST(TrialCases, PlugThreeMillimetresOffJams) {
  const InsertionCase c = Insertion();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome outcome = RunTrial(c.scene, model, c.grasp, Translation(0.003, 0, 0) * c.x_f);
  EXPECT_FALSE(outcome.success);
  EXPECT_EQ(outcome.stage, TrialStage::kPlace) << ToString(outcome.stage) << ": " << outcome.reason;
  EXPECT_NE(outcome.reason.find("jammed"), std::string::npos) << outcome.reason;
}

}  // namespace
}  // namespace placegrasp

namespace placegrasp {
namespace {

// The convergence check behind the default time step (README "Physics trials"): halving it
// changes no verdict of the cases above.
TEST(TrialCases, HalvingTheTimeStepChangesNoVerdict) {
  PhysicsSettings fine;
  fine.timestep = 0.5 * PhysicsSettings().timestep;
  const auto verdicts = [](const PhysicsSettings& settings) {
    std::vector<std::string> out;
    const auto run = [&](const Scene& scene, const Grasp& grasp, const Eigen::Isometry3d& x_f) {
      const PhysicsModel model(scene, settings);
      const TrialOutcome o = RunTrial(scene, model, grasp, x_f);
      out.push_back(std::string(ToString(o.stage)) + (o.success ? " success" : " failure"));
    };
    const HangingCase hanging = Hanging();
    const MugParameters& mug = *hanging.scene.object.procedural_mug;
    run(hanging.scene, RimGrasp(hanging.scene.object, mug), hanging.x_f);
    run(hanging.scene, RimGrasp(hanging.scene.object, mug), Translation(0, 0, -0.02) * hanging.x_f);
    const PlacingCase placing = Placing();
    run(placing.scene, SideRimGrasp(placing.scene.object, mug), placing.x_f);
    run(placing.scene, SideRimGrasp(placing.scene.object, mug),
        Translation(-0.09, 0, 0) * placing.x_f);
    const InsertionCase insertion = Insertion();
    for (double off : {0.0, 0.0008, 0.003}) {
      run(insertion.scene, insertion.grasp, Translation(off, 0, 0) * insertion.x_f);
    }
    return out;
  };
  EXPECT_EQ(verdicts(PhysicsSettings()), verdicts(fine));
}

TEST(TrialCases, SceneWithoutTaskIsRefused) {
  HangingCase c = Hanging();
  c.scene.task.reset();
  const PhysicsModel model(c.scene, {});
  try {
    RunTrial(c.scene, model, RimGrasp(c.scene.object, *c.scene.object.procedural_mug), c.x_f);
    FAIL() << "a scene without task: was run";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("add `task:"), std::string::npos) << e.what();
  }
}

// The simulated hand slides its jaws; a linkage gripper is refused with a sentence, a URDF of
// sliding jaws becomes mesh geoms on the slide joints.
TEST(TrialCases, TheHandTakesSlidingUrdfJawsAndRefusesALinkage) {
  test::TemporaryDirectory dir;
  HangingCase c = Hanging();
  UrdfGripperSpec spec;
  spec.urdf = dir.File("linkage.urdf");
  std::ofstream(spec.urdf) << test::LinkageUrdf();
  spec.tcp_link = "palm", spec.left_finger = "left", spec.right_finger = "right";
  spec.left_pad = spec.right_pad = Eigen::Vector3d(0, 0, test::kLinkagePad);
  c.scene.gripper =
      GripperGeometry::FromMeshes(std::make_shared<MeshGripper>(ReadUrdfGripper(spec)), spec, {});
  try {
    const PhysicsModel model(c.scene, {});
    FAIL() << "a linkage was simulated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("physics trials simulate jaws that"), std::string::npos)
        << e.what();
  }
  // Box fingers stay boxes in physics (a mesh pair gets one contact point); a mesh palm is a
  // mesh geom.
  WritePly(BoxMesh({0.03, 0.12, 0.04}), dir.File("palm.ply"));
  spec.urdf = dir.File("jaws.urdf");
  std::ofstream(spec.urdf) << test::PrismaticUrdf(0.04, "", "<mesh filename=\"palm.ply\"/>");
  spec.X_LT.translation() = Eigen::Vector3d(0, 0, 0.02);
  spec.left_pad = spec.right_pad = Eigen::Vector3d(0, 0, 0.02);
  c.scene.gripper =
      GripperGeometry::FromMeshes(std::make_shared<MeshGripper>(ReadUrdfGripper(spec)), spec, {});
  const PhysicsModel model(c.scene, {});
  EXPECT_NE(model.mjcf().find("<geom name=\"palm_0\" type=\"mesh\" mesh=\"gripper_part0\""),
            std::string::npos);
  EXPECT_NE(model.mjcf().find("<geom name=\"finger_left_1\" type=\"box\""), std::string::npos);
}

TEST(TrialCases, SameInputsSameOutcome) {
  const InsertionCase c = Insertion();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome a = RunTrial(c.scene, model, c.grasp, c.x_f);
  const TrialOutcome b = RunTrial(c.scene, model, c.grasp, c.x_f);
  EXPECT_EQ(a.X_WO_final.matrix(), b.X_WO_final.matrix());
  EXPECT_EQ(a.reason, b.reason);
}

// A worker's state runs trial after trial: what ran before (here a jam with the compliant
// wrist) leaves nothing behind.
TEST(TrialCases, AStateServesTrialAfterTrial) {
  const InsertionCase c = Insertion();
  const PhysicsModel model(c.scene, {});
  const TrialOutcome fresh = RunTrial(c.scene, model, c.grasp, c.x_f);
  PhysicsState state(model);
  RunTrial(c.scene, state, c.grasp, Translation(0.003, 0, 0) * c.x_f);
  const TrialOutcome reused = RunTrial(c.scene, state, c.grasp, c.x_f);
  EXPECT_EQ(fresh.X_WO_final.matrix(), reused.X_WO_final.matrix());
  EXPECT_EQ(fresh.reason, reused.reason);
  EXPECT_EQ(fresh.sim_time, reused.sim_time);
}

}  // namespace
}  // namespace placegrasp
