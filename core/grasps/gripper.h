#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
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

  /// @throws std::invalid_argument naming the preset; known: generic, franka_panda, robotiq_2f85.
  static GripperGeometry FromPreset(const std::string& name);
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

/// The exact signed distance (frame G) to the union of a gripper's boxes at one width: exact
/// outside; inside, the depth in the deepest box. Build once per width, query many times.
class GripperBoxesSdf {
 public:
  explicit GripperBoxesSdf(const std::vector<GripperBox>& boxes);
  double Distance(const Eigen::Vector3d& p_G) const;

 private:
  std::vector<Eigen::Isometry3d> X_BG_;
  std::vector<BoxSdf> fields_;
};

/// The gripper as collision geometry at a given opening width: boxes, their surface samples and
/// covering radius, the analytic SDF, and a triangle mesh.
class GripperModel {
 public:
  /// @param sample_spacing largest distance between neighbouring surface samples (> 0).
  /// @throws std::invalid_argument when the geometry or the spacing is invalid.
  GripperModel(const GripperGeometry& geometry, double sample_spacing);

  const GripperGeometry& geometry() const { return geometry_; }
  double sample_spacing() const { return spacing_; }

  /// @throws std::invalid_argument unless 0 ≤ width ≤ max_opening.
  std::vector<GripperBox> Boxes(double width) const;

  /// Points on every box face (gridded, corners and edges included) in frame G, fingertips
  /// first (they collide most often, so ordered searches stop sooner).
  std::vector<Eigen::Vector3d> SurfaceSamples(double width) const;

  /// The samples of one box's faces, in frame G.
  std::vector<Eigen::Vector3d> BoxSurfaceSamples(const GripperBox& box) const;

  /// Every point of the boxes' surfaces lies within this distance of a sample (the half-diagonal
  /// of the largest face cell): the r_c of DESIGN §3.
  double CoveringRadius() const { return covering_radius_; }

  /// Exact signed distance from p_G to the union of the boxes (exact outside; inside, the depth
  /// in the deepest box).
  double Distance(const Eigen::Vector3d& p_G, double width) const;

  /// Centre and radius (in G) of a sphere enclosing all boxes at any width ≤ max_opening.
  Eigen::Vector3d BoundingSphereCentre() const { return sphere_centre_; }
  double BoundingSphereRadius() const { return sphere_radius_; }

  TriangleMesh Mesh(double width) const;

 private:
  GripperGeometry geometry_;
  double spacing_, covering_radius_;
  Eigen::Vector3d sphere_centre_;
  double sphere_radius_;
};

}  // namespace placegrasp
