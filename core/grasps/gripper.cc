#include "core/grasps/gripper.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/geometry/procedural_meshes.h"
#include "core/geometry/surface_samples.h"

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

GripperGeometry GripperGeometry::FromMeshes(std::shared_ptr<const MeshGripper> mesh,
                                            std::optional<UrdfGripperSpec> urdf,
                                            std::vector<GripperMeshSpec> mesh_list) {
  GripperGeometry g;
  g.preset = urdf ? "urdf" : "meshes";
  g.max_opening = mesh->max_opening();
  // The box sizes the grasp detectors read: the bounds, at the widest opening, of the left
  // jaw's parts (finger) and of the palm's parts (palm).
  Eigen::AlignedBox3d finger, palm;
  const std::vector<Eigen::Isometry3d> X_GP = mesh->PartPoses(g.max_opening);
  for (size_t i = 0; i < X_GP.size(); ++i) {
    const GripperPart& part = mesh->parts()[i];
    if (part.side == GripperSide::kRight) continue;
    Eigen::AlignedBox3d& bounds = part.side == GripperSide::kPalm ? palm : finger;
    for (const Eigen::Vector3d& v : part.mesh_L.vertices) bounds.extend(X_GP[i] * v);
  }
  if (!finger.isEmpty()) {
    g.finger_width = finger.sizes().x(), g.finger_thickness = finger.sizes().y();
    g.finger_length = finger.sizes().z();
  }
  if (!palm.isEmpty()) g.palm_size = palm.sizes();
  g.mesh = std::move(mesh);
  g.urdf = std::move(urdf);
  g.mesh_list = std::move(mesh_list);
  return g;
}

void GripperGeometry::Validate() const {
  if (mesh) {
    if (max_opening != mesh->max_opening()) {
      throw std::invalid_argument("gripper max_opening differs from its mesh gripper's");
    }
    return;
  }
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
  if (is_mesh()) {
    PrepareMeshParts();
    return;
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

void GripperModel::PrepareMeshParts() {
  const MeshGripper& mesh = *geometry_.mesh;
  std::map<int, int> group_of_link;  // numbered in the order of the links' first parts
  for (const GripperPart& part : mesh.parts()) {
    const int next = static_cast<int>(group_of_link.size());
    part_groups_.push_back(group_of_link.emplace(part.link, next).first->second);
    auto samples = SampleSurface(part.mesh_L, spacing_);
    covering_radius_ = std::max(covering_radius_, samples.covering_radius);
    part_samples_.push_back(std::move(samples.points));
    part_fields_.push_back(std::make_shared<MeshSdf>(part.mesh_L, part.name));
  }
  // Enclosing sphere over the opening range: the vertices at kWidths widths, padded by the most
  // any vertex moves between neighbouring widths, which covers the positions in between (a
  // prismatic jaw's vertices move on straight lines; a linkage's on arcs, whose length between
  // close widths exceeds the chord by a factor 1 + O(step²), covered by the 1 % margin).
  constexpr int kWidths = 33;
  std::vector<std::vector<Eigen::Vector3d>> vertices(kWidths);
  Eigen::AlignedBox3d bounds;
  double pad = 0;
  for (int k = 0; k < kWidths; ++k) {
    const double w = min_opening() + (geometry_.max_opening - min_opening()) * k / (kWidths - 1);
    const std::vector<Eigen::Isometry3d> X_GP = mesh.PartPoses(w);
    for (size_t i = 0; i < X_GP.size(); ++i) {
      for (const Eigen::Vector3d& v : mesh.parts()[i].mesh_L.vertices) {
        vertices[k].push_back(X_GP[i] * v);
        bounds.extend(vertices[k].back());
      }
    }
    for (size_t j = 0; k > 0 && j < vertices[k].size(); ++j) {
      pad = std::max(pad, (vertices[k][j] - vertices[k - 1][j]).norm());
    }
  }
  sphere_centre_ = bounds.center();
  sphere_radius_ = 0;
  for (const std::vector<Eigen::Vector3d>& at_width : vertices) {
    for (const Eigen::Vector3d& v : at_width) {
      sphere_radius_ = std::max(sphere_radius_, (v - sphere_centre_).norm());
    }
  }
  sphere_radius_ += 1.01 * pad;
}

std::vector<GripperPiece> GripperModel::Pieces(double width) const {
  std::vector<GripperPiece> pieces;
  if (is_mesh()) {
    const std::vector<Eigen::Isometry3d> X_GP = geometry_.mesh->PartPoses(width);
    for (size_t i = 0; i < X_GP.size(); ++i) {
      const GripperPart& part = geometry_.mesh->parts()[i];
      pieces.push_back({part.name, part.side, X_GP[i], Eigen::Vector3d::Zero(), &part.mesh_L});
    }
    return pieces;
  }
  for (const GripperBox& box : Boxes(width)) {
    const GripperSide side = box.name == "palm"          ? GripperSide::kPalm
                             : box.name == "left_finger" ? GripperSide::kLeft
                                                         : GripperSide::kRight;
    pieces.push_back({box.name, side, box.X_GB, box.size});
  }
  return pieces;
}

std::vector<GripperBox> GripperModel::Boxes(double width) const {
  if (is_mesh()) throw std::logic_error("a mesh gripper has no boxes; use GripperModel::Pieces");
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

int GripperModel::RigidGroup(int piece) const { return is_mesh() ? part_groups_.at(piece) : piece; }

std::vector<Eigen::Vector3d> GripperModel::PieceSurfaceSamples(int index,
                                                               const GripperPiece& piece) const {
  if (piece.is_box()) return BoxSurfaceSamples({piece.name, piece.X_GP, piece.box_size});
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(part_samples_.at(index).size());
  for (const Eigen::Vector3d& p_P : part_samples_[index]) samples.push_back(piece.X_GP * p_P);
  return samples;
}

std::vector<Eigen::Vector3d> GripperModel::SurfaceSamples(double width) const {
  std::vector<Eigen::Vector3d> samples;
  const std::vector<GripperPiece> pieces = Pieces(width);
  for (size_t i = 0; i < pieces.size(); ++i) {
    const std::vector<Eigen::Vector3d> piece_samples = PieceSurfaceSamples(i, pieces[i]);
    samples.insert(samples.end(), piece_samples.begin(), piece_samples.end());
  }
  // Fingertips first: sort by descending z (stable keeps the per-face order otherwise).
  std::stable_sort(
      samples.begin(), samples.end(),
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() > b.z(); });
  return samples;
}

GripperSdf::GripperSdf(const GripperModel& gripper, double width)
    : GripperSdf(gripper, gripper.Pieces(width)) {}

GripperSdf::GripperSdf(const GripperModel& gripper, const std::vector<GripperPiece>& pieces) {
  for (const GripperPiece& piece : pieces) {
    X_PG_.push_back(piece.X_GP.inverse());
    if (piece.is_box()) boxes_.emplace_back(piece.box_size);
  }
  mesh_parts_ = gripper.part_fields_;
}

double GripperSdf::Distance(const Eigen::Vector3d& p_G) const {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < boxes_.size(); ++i) d = std::min(d, boxes_[i].Distance(X_PG_[i] * p_G));
  for (size_t i = 0; i < mesh_parts_.size(); ++i) {
    d = std::min(d, mesh_parts_[i]->Distance(X_PG_[i] * p_G));
  }
  return d;
}

double GripperModel::Distance(const Eigen::Vector3d& p_G, double width) const {
  return GripperSdf(*this, width).Distance(p_G);
}

TriangleMesh GripperModel::Mesh(double width) const {
  if (is_mesh()) return geometry_.mesh->Mesh(width);
  TriangleMesh mesh;
  for (const GripperBox& box : Boxes(width)) mesh.Append(BoxMesh(box.size).Transformed(box.X_GB));
  return mesh;
}

}  // namespace placegrasp
