#include "sim/box_decomposition.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/mesh_io.h"
#include "core/geometry/procedural_meshes.h"
#include "core/sdf/primitive_sdf.h"
#include "sim/physics_settings.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

bool InsideAnyBox(const std::vector<BoxPiece>& boxes, const Eigen::Vector3d& p) {
  for (const BoxPiece& b : boxes) {
    if (((p - b.centre).cwiseAbs() - 0.5 * b.size).maxCoeff() < 0) return true;
  }
  return false;
}

// A washer (a ring of square section around a 30 mm hole): concave, closed, one shell.
TriangleMesh Washer() {
  return RevolveProfile({{0.015, 0.0}, {0.03, 0.0}, {0.03, 0.01}, {0.015, 0.01}}, 64);
}

TEST(BoxDecomposition, StaysWithinItsBoundAndKeepsHolesOpen) {
  for (double h : {0.001, 0.002}) {
    DecompositionOptions options;
    options.voxel = h;
    const TriangleMesh washer = Washer();
    const std::vector<BoxPiece> boxes = DecomposeIntoBoxes(washer, "the washer", options);
    const DecompositionError error = MeasureDecomposition(washer, boxes, h, 0.0005);
    SCOPED_TRACE(FormatDecompositionError(error));
    EXPECT_LE(error.pieces_to_mesh, error.bound + 1e-9);
    EXPECT_LE(error.mesh_to_pieces, 2 * error.bound);  // the washer is thicker than a cell
    EXPECT_NEAR(error.volume_ratio, 1.0, 0.15);
    EXPECT_FALSE(InsideAnyBox(boxes, Eigen::Vector3d(0, 0, 0.005)));  // the hole is open
    EXPECT_FALSE(InsideAnyBox(boxes, Eigen::Vector3d(0.0135, 0, 0.005)));
    EXPECT_TRUE(InsideAnyBox(boxes, Eigen::Vector3d(0.0225, 0, 0.005)));
  }
}

// The cap on a box's side splits boxes without changing what they cover: the same cells,
// so the same volume, and no side beyond the cap.
TEST(BoxDecomposition, CappedBoxesCoverTheSameCells) {
  const TriangleMesh washer = Washer();
  DecompositionOptions uncapped, capped;
  uncapped.voxel = capped.voxel = 0.001;
  uncapped.max_box_side = 1e7, capped.max_box_side = 0.0055;  // 1e7 m: 1e10 cells, clamped
  const std::vector<BoxPiece> long_boxes = DecomposeIntoBoxes(washer, "the washer", uncapped);
  const std::vector<BoxPiece> short_boxes = DecomposeIntoBoxes(washer, "the washer", capped);
  const auto volume = [](const std::vector<BoxPiece>& boxes) {
    double v = 0;
    for (const BoxPiece& box : boxes) v += box.size.prod();
    return v;
  };
  double longest = 0;
  for (const BoxPiece& box : short_boxes) longest = std::max(longest, box.size.maxCoeff());
  EXPECT_GT(short_boxes.size(), long_boxes.size());
  EXPECT_NEAR(volume(short_boxes), volume(long_boxes), 1e-12);
  EXPECT_LE(longest, 0.005 + 1e-12);  // 5 whole cells of 1 mm
  capped.max_box_side = 0;
  EXPECT_THROW(DecomposeIntoBoxes(washer, "the washer", capped), std::invalid_argument);
}

TEST(BoxDecomposition, ProceduralMugKeepsItsHandleHoleOpen) {
  const MugParameters mug;
  DecompositionOptions options;
  options.voxel = PhysicsSettings().object_voxel;
  const std::vector<BoxPiece> boxes = DecomposeIntoBoxes(MugMesh(mug), "the mug", options);
  // The middle of the handle's hole, and the cup's inside.
  const double hole = mug.radius - 0.5 * mug.wall + 0.5 * mug.handle_radius;
  EXPECT_FALSE(InsideAnyBox(boxes, Eigen::Vector3d(hole + 0.003, 0, mug.handle_height)));
  EXPECT_FALSE(InsideAnyBox(boxes, Eigen::Vector3d(0, 0, 0.5 * mug.height)));
  EXPECT_TRUE(
      InsideAnyBox(boxes, Eigen::Vector3d(mug.radius - 0.5 * mug.wall, 0, 0.5 * mug.height)));
}

TEST(BoxDecomposition, RefusesGridsBeyondTheCapWithTheVoxelThatFits) {
  DecompositionOptions options;
  options.voxel = 0.0001;
  options.max_cells = 1000000;
  try {
    DecomposeIntoBoxes(Washer(), "the washer", options);
    FAIL() << "a grid beyond the cap was built";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use a voxel of"), std::string::npos) << e.what();
  }
}

// The shared meshes the physics uses (README "Physics trials" reports these numbers): boxes
// never reach beyond h·√3/2 of the mesh, and the mesh's surface is never farther than stated
// from the boxes.
TEST(BoxDecomposition, SharedMugsRackAndShelf) {
  const std::string data = test::SharedDataDir();
  if (data.empty()) GTEST_SKIP() << "no shared meshes (set PLACEGRASP_DATA)";
  const PhysicsSettings settings;
  struct Case {
    std::string path;
    double scale, voxel, most_missed;
  };
  for (const Case& c : std::vector<Case>{
           {"/meshes/ycb/025_mug/nontextured.ply", 1.0, settings.object_voxel, 0.0015},
           {"/meshes/google_scanned_objects/Room_Essentials_Mug_White_Yellow/model.obj", 1.0,
            settings.object_voxel, 0.0015},
           {"/meshes/ndf_robot/simple_rack.obj", 0.75, settings.environment_voxel, 0.0015},
           {"/meshes/ndf_robot/shelf_back.obj", 1.0, settings.environment_voxel, 0.001}}) {
    const TriangleMesh mesh = LoadMesh(data + c.path).Scaled(c.scale);
    DecompositionOptions options;
    options.voxel = c.voxel;
    const std::vector<BoxPiece> boxes = DecomposeIntoBoxes(mesh, c.path, options);
    const DecompositionError error = MeasureDecomposition(mesh, boxes, c.voxel, 0.002);
    std::cout << c.path << ": " << FormatDecompositionError(error) << "\n";
    EXPECT_LE(error.pieces_to_mesh, error.bound + 1e-9) << c.path;
    EXPECT_LE(error.mesh_to_pieces, c.most_missed) << c.path;
  }
}

}  // namespace
}  // namespace placegrasp
