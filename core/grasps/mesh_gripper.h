#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/grasps/gripper_kinematics.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// Which jaw a part of the gripper moves with.
enum class GripperSide { kPalm, kLeft, kRight };

inline constexpr EnumName<GripperSide> kGripperSideNames[] = {
    {GripperSide::kPalm, "palm"}, {GripperSide::kLeft, "left"}, {GripperSide::kRight, "right"}};

/// How far along G's +y a piece on `side` moves per unit of opening when the jaws slide: the
/// left jaw +1/2, the right −1/2, the palm 0.
inline double JawSlide(GripperSide side) {
  return side == GripperSide::kPalm ? 0.0 : side == GripperSide::kLeft ? 0.5 : -0.5;
}

/// One rigid piece of a mesh gripper: a closed triangle mesh in its link's frame.
struct GripperPart {
  std::string name;  ///< where it came from, for messages: "link 'hand' collision 0"
  int link = 0;
  GripperSide side = GripperSide::kPalm;
  TriangleMesh mesh_L;
  /// A part given as a box (a URDF <box>): its full size and pose in the link frame, which the
  /// physics simulates as a box (MuJoCo 2.2 gives a mesh pair one contact point, a box pair up
  /// to eight); zero for a mesh.
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
};

/// A gripper made of meshes on a kinematic tree: a URDF's links (ReadUrdfGripper), or meshes
/// on the palm and the two jaws (MeshListGripper). Every part is closed, so that a point can be
/// told inside or outside it.
class MeshGripper {
 public:
  /// @param max_opening the widest opening used (≤ the kinematics' own); 0 takes the kinematics'.
  /// @throws std::invalid_argument when there is no part, a part is not closed, the whole
  /// gripper's size looks like millimetres, or max_opening lies outside the opening range.
  MeshGripper(GripperKinematics kinematics, std::vector<GripperPart> parts, double max_opening);

  const GripperKinematics& kinematics() const { return kinematics_; }
  const std::vector<GripperPart>& parts() const { return parts_; }
  double min_opening() const { return kinematics_.min_opening(); }
  double max_opening() const { return max_opening_; }

  /// Every part's pose in G at opening `width`.
  /// @throws std::invalid_argument unless min_opening ≤ width ≤ max_opening.
  std::vector<Eigen::Isometry3d> PartPoses(double width) const;
  /// All parts as one mesh in G at `width`.
  TriangleMesh Mesh(double width) const;

 private:
  GripperKinematics kinematics_;
  std::vector<GripperPart> parts_;
  double max_opening_;
};

/// One mesh of a gripper given without a URDF, posed in G with the jaws closed (w = 0): a left
/// part moves by +w/2 along y as the gripper opens, a right part by −w/2, a palm part stays.
struct GripperMeshSpec {
  std::string path;
  Eigen::Isometry3d X_GM = Eigen::Isometry3d::Identity();
  double scale = 1;
  GripperSide moves_with = GripperSide::kPalm;
};

/// @throws std::invalid_argument naming the mesh file when it cannot be read, is not closed, or
/// the gripper looks like millimetres; or when max_opening is not positive.
MeshGripper MeshListGripper(const std::vector<GripperMeshSpec>& meshes, double max_opening);

}  // namespace placegrasp
