#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/grasps/mesh_gripper.h"
#include "core/grasps/urdf_gripper.h"
#include "core/sdf/mesh_sdf.h"
#include "core/sdf/primitive_sdf.h"

namespace placegrasp {

/// The parallel-jaw gripper's dimensions (DESIGN §2), in metres, in gripper frame G: origin at
/// the TCP midway between the finger pads, +z approach, +y closing axis, +x = y × z.
struct GripperGeometry {
  std::string preset = "generic";
  double finger_length = 0.05;                  ///< along z; fingers span z ∈ [−L/2, L/2]
  double finger_width = 0.02;                   ///< along x
  double finger_thickness = 0.01;               ///< along y; inner faces at y = ±w/2
  Eigen::Vector3d palm_size{0.03, 0.12, 0.04};  ///< behind the fingers, z ∈ [−L/2 − palm_z, −L/2]
  double max_opening = 0.08;

  /// A gripper of meshes in place of the boxes above (preset "urdf" or "meshes"), with what it
  /// was read from, so that scene files can write it back; max_opening is then the mesh
  /// gripper's.
  std::shared_ptr<const MeshGripper> mesh;
  std::optional<UrdfGripperSpec> urdf;
  std::vector<GripperMeshSpec> mesh_list;
  /// The gripper file it was read from (ReadGripperFile, `--gripper`), or empty: results name
  /// it, so that view and trial take the gripper that judged them.
  std::string file;

  /// @throws std::invalid_argument naming the preset; known: generic, franka_panda, robotiq_2f85.
  static GripperGeometry FromPreset(const std::string& name);
  /// A mesh gripper's geometry (preset "urdf" when `urdf` is given, else "meshes"); the box
  /// sizes, which the grasp detectors read, become the bounds of its left jaw's and its palm's
  /// parts at the widest opening.
  static GripperGeometry FromMeshes(std::shared_ptr<const MeshGripper> mesh,
                                    std::optional<UrdfGripperSpec> urdf,
                                    std::vector<GripperMeshSpec> mesh_list);
  /// @throws std::invalid_argument naming the first field that is not positive and finite, or a
  /// palm too narrow to carry the fingers at full opening.
  void Validate() const;
};

/// One collision box of the gripper: its pose in G and full size.
struct GripperBox {
  std::string name;  ///< "palm", "left_finger", "right_finger"
  Eigen::Isometry3d X_GB;
  Eigen::Vector3d size;
};

/// One rigid piece of the gripper at a width: a box of a box gripper, or a part of a mesh
/// gripper.
struct GripperPiece {
  std::string name;
  GripperSide side;
  Eigen::Isometry3d X_GP;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< a box: its full size, centred on X_GP
  const TriangleMesh* mesh = nullptr;  ///< a mesh part: its closed mesh, in its own frame
  bool is_box() const { return mesh == nullptr; }
};

/// The gripper as collision geometry at a given opening width: its pieces (boxes, or the parts
/// of a mesh gripper), their surface samples and covering radius, the exact SDF, and a triangle
/// mesh.
class GripperModel {
 public:
  /// @param sample_spacing largest distance between neighbouring surface samples (> 0).
  /// @throws std::invalid_argument when the geometry or the spacing is invalid.
  GripperModel(const GripperGeometry& geometry, double sample_spacing);

  const GripperGeometry& geometry() const { return geometry_; }
  double sample_spacing() const { return spacing_; }

  bool is_mesh() const { return geometry_.mesh != nullptr; }
  /// The narrowest opening: 0 for the boxes, the closed pads' distance for a mesh gripper.
  double min_opening() const { return is_mesh() ? geometry_.mesh->min_opening() : 0.0; }

  /// The boxes of a box gripper.
  /// @throws std::invalid_argument unless 0 ≤ width ≤ max_opening; std::logic_error for a mesh
  /// gripper (use Pieces).
  std::vector<GripperBox> Boxes(double width) const;
  /// Every piece at `width`, in a fixed order (a box gripper's boxes as Boxes gives them).
  /// @throws std::invalid_argument unless min_opening ≤ width ≤ max_opening.
  std::vector<GripperPiece> Pieces(double width) const;

  /// Points on every piece's surface in frame G, fingertips first (they collide most often, so
  /// ordered searches stop sooner): gridded box faces (corners and edges included), or a mesh
  /// part's SampleSurface rows.
  std::vector<Eigen::Vector3d> SurfaceSamples(double width) const;

  /// The samples of one box's faces, in frame G.
  std::vector<Eigen::Vector3d> BoxSurfaceSamples(const GripperBox& box) const;
  /// Pieces of one rigid group move together: a box is its own group, a mesh gripper's parts
  /// are grouped by link. Groups are numbered 0, 1, … in the order of their first piece.
  int RigidGroup(int piece) const;
  /// The samples of piece `index` (of Pieces) placed at its pose `piece.X_GP`, in frame G.
  std::vector<Eigen::Vector3d> PieceSurfaceSamples(int index, const GripperPiece& piece) const;

  /// Every point of the pieces' surfaces lies within this distance of a sample (boxes: the
  /// half-diagonal of the largest face cell; meshes: SampleSurface's covering radius): the r_c of
  /// DESIGN §3.
  double CoveringRadius() const { return covering_radius_; }

  /// Exact signed distance from p_G to the union of the pieces (exact outside; inside, the depth
  /// in the deepest piece).
  double Distance(const Eigen::Vector3d& p_G, double width) const;

  /// Centre and radius (in G) of a sphere enclosing all pieces at any width ≤ max_opening.
  Eigen::Vector3d BoundingSphereCentre() const { return sphere_centre_; }
  double BoundingSphereRadius() const { return sphere_radius_; }

  TriangleMesh Mesh(double width) const;

 private:
  friend class GripperSdf;
  void PrepareMeshParts();

  GripperGeometry geometry_;
  double spacing_, covering_radius_;
  Eigen::Vector3d sphere_centre_;
  double sphere_radius_;
  // A mesh gripper's parts: their samples and exact fields, each in the part's frame.
  std::vector<std::vector<Eigen::Vector3d>> part_samples_;
  std::vector<std::shared_ptr<const MeshSdf>> part_fields_;
  std::vector<int> part_groups_;  // RigidGroup of each part
};

/// The exact signed distance (frame G) to the union of a gripper's pieces at one width: exact
/// outside; inside, the depth in the deepest piece. Build once per width, query many times.
class GripperSdf {
 public:
  GripperSdf(const GripperModel& gripper, double width);
  /// The same from the gripper's pieces at that width, when the caller has them already.
  GripperSdf(const GripperModel& gripper, const std::vector<GripperPiece>& pieces);
  double Distance(const Eigen::Vector3d& p_G) const;

 private:
  std::vector<Eigen::Isometry3d> X_PG_;
  std::vector<BoxSdf> boxes_;                               // box pieces, or
  std::vector<std::shared_ptr<const MeshSdf>> mesh_parts_;  // mesh parts
};

}  // namespace placegrasp
