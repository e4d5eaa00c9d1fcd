#include "core/grasps/gripper.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

void RequirePositive(double value, const std::string& field) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream m;
    m << "gripper " << field << " must be a positive length in metres, got " << value;
    throw std::invalid_argument(m.str());
  }
}

// Grid of points on the face of a box: `axis` is the face normal's axis, `side` ±1.
void SampleFace(const GripperBox& box, int axis, double side, double spacing,
                std::vector<Eigen::Vector3d>* out, double* covering_radius) {
  const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
  const int nu = std::max(1, static_cast<int>(std::ceil(box.size[u_axis] / spacing - 1e-9)));
  const int nv = std::max(1, static_cast<int>(std::ceil(box.size[v_axis] / spacing - 1e-9)));
  const double du = box.size[u_axis] / nu, dv = box.size[v_axis] / nv;
  *covering_radius = std::max(*covering_radius, 0.5 * std::hypot(du, dv));
  for (int a = 0; a <= nu; ++a) {
    for (int b = 0; b <= nv; ++b) {
      Eigen::Vector3d p_B;
      p_B[axis] = side * 0.5 * box.size[axis];
      p_B[u_axis] = -0.5 * box.size[u_axis] + a * du;
      p_B[v_axis] = -0.5 * box.size[v_axis] + b * dv;
      out->push_back(box.X_GB * p_B);
    }
  }
}

}  // namespace

GripperGeometry GripperGeometry::FromPreset(const std::string& name) {
  GripperGeometry g;
  g.preset = name;
  if (name == "generic") return g;
  if (name == "franka_panda") {
    // Franka Hand: 0.08 m stroke (maker's data sheet); hand body 0.063 × 0.204 m as in
    // franka_ros hand_collision.stl; finger 0.021 wide and 0.054 long as in finger_visual.dae.
    g.finger_length = 0.054, g.finger_width = 0.021, g.finger_thickness = 0.02;
    g.palm_size = {0.063, 0.204, 0.065};
    g.max_opening = 0.08;
    return g;
  }
  if (name == "robotiq_2f85") {
    // Robotiq 2F-85: 0.085 m stroke and 22 mm wide pads (maker's manual); the base and linkage
    // are enclosed by one palm box.
    g.finger_length = 0.04, g.finger_width = 0.022, g.finger_thickness = 0.012;
    g.palm_size = {0.075, 0.15, 0.1};
    g.max_opening = 0.085;
    return g;
  }
  throw std::invalid_argument("unknown gripper preset '" + name +
                              "'; use generic, franka_panda or robotiq_2f85");
}

void GripperGeometry::Validate() const {
  RequirePositive(finger_length, "finger_length");
  RequirePositive(finger_width, "finger_width");
  RequirePositive(finger_thickness, "finger_thickness");
  RequirePositive(palm_size.x(), "palm_size[0]");
  RequirePositive(palm_size.y(), "palm_size[1]");
  RequirePositive(palm_size.z(), "palm_size[2]");
  RequirePositive(max_opening, "max_opening");
  // A tolerance of 1e-9 m: 0.1 + 2·0.01 is 0.12000000000000001 in floating point.
  if (palm_size.y() < max_opening + 2 * finger_thickness - 1e-9) {
    std::ostringstream m;
    m << "gripper palm_size[1] = " << palm_size.y()
      << " m is narrower than the open fingers (max_opening + 2·finger_thickness = "
      << max_opening + 2 * finger_thickness << " m)";
    throw std::invalid_argument(m.str());
  }
}

GripperModel::GripperModel(const GripperGeometry& geometry, double sample_spacing)
    : geometry_(geometry), spacing_(sample_spacing), covering_radius_(0) {
  geometry_.Validate();
  if (!(sample_spacing > 0) || !std::isfinite(sample_spacing)) {
    throw std::invalid_argument("gripper sample spacing must be positive, got " +
                                std::to_string(sample_spacing));
  }
  std::vector<Eigen::Vector3d> unused;
  for (const GripperBox& box : Boxes(geometry_.max_opening)) {
    for (int axis = 0; axis < 3; ++axis) {
      SampleFace(box, axis, 1.0, spacing_, &unused, &covering_radius_);
    }
  }
  // Enclosing sphere: centred between the palm's back and the fingertips on the z axis.
  const GripperGeometry& g = geometry_;
  const double z_back = -0.5 * g.finger_length - g.palm_size.z(), z_tip = 0.5 * g.finger_length;
  sphere_centre_ = Eigen::Vector3d(0, 0, 0.5 * (z_back + z_tip));
  const double half_x = 0.5 * std::max(g.palm_size.x(), g.finger_width);
  const double half_y = std::max(0.5 * g.palm_size.y(), 0.5 * g.max_opening + g.finger_thickness);
  sphere_radius_ = Eigen::Vector3d(half_x, half_y, 0.5 * (z_tip - z_back)).norm();
}

std::vector<GripperBox> GripperModel::Boxes(double width) const {
  const GripperGeometry& g = geometry_;
  if (!(width >= 0) || width > g.max_opening + 1e-12) {
    std::ostringstream m;
    m << "grasp width " << width << " m is outside [0, max_opening = " << g.max_opening << "]";
    throw std::invalid_argument(m.str());
  }
  const Eigen::Vector3d finger_size(g.finger_width, g.finger_thickness, g.finger_length);
  const double finger_y = 0.5 * width + 0.5 * g.finger_thickness;
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = left, palm = left;
  left.translation() = Eigen::Vector3d(0, finger_y, 0);
  right.translation() = Eigen::Vector3d(0, -finger_y, 0);
  palm.translation() = Eigen::Vector3d(0, 0, -0.5 * g.finger_length - 0.5 * g.palm_size.z());
  return {{"left_finger", left, finger_size},
          {"right_finger", right, finger_size},
          {"palm", palm, g.palm_size}};
}

std::vector<Eigen::Vector3d> GripperModel::BoxSurfaceSamples(const GripperBox& box) const {
  std::vector<Eigen::Vector3d> samples;
  double unused = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {1.0, -1.0}) SampleFace(box, axis, side, spacing_, &samples, &unused);
  }
  return samples;
}

std::vector<Eigen::Vector3d> GripperModel::SurfaceSamples(double width) const {
  std::vector<Eigen::Vector3d> samples;
  for (const GripperBox& box : Boxes(width)) {
    const std::vector<Eigen::Vector3d> box_samples = BoxSurfaceSamples(box);
    samples.insert(samples.end(), box_samples.begin(), box_samples.end());
  }
  // Fingertips first: sort by descending z (stable keeps the per-face order otherwise).
  std::stable_sort(
      samples.begin(), samples.end(),
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() > b.z(); });
  return samples;
}

GripperBoxesSdf::GripperBoxesSdf(const std::vector<GripperBox>& boxes) {
  for (const GripperBox& box : boxes) {
    X_BG_.push_back(box.X_GB.inverse());
    fields_.emplace_back(box.size);
  }
}

double GripperBoxesSdf::Distance(const Eigen::Vector3d& p_G) const {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < fields_.size(); ++i) d = std::min(d, fields_[i].Distance(X_BG_[i] * p_G));
  return d;
}

double GripperModel::Distance(const Eigen::Vector3d& p_G, double width) const {
  return GripperBoxesSdf(Boxes(width)).Distance(p_G);
}

TriangleMesh GripperModel::Mesh(double width) const {
  TriangleMesh mesh;
  for (const GripperBox& box : Boxes(width)) mesh.Append(BoxMesh(box.size).Transformed(box.X_GB));
  return mesh;
}

}  // namespace placegrasp
