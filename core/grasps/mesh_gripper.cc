#include "core/grasps/mesh_gripper.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_report.h"

namespace placegrasp {

MeshGripper::MeshGripper(GripperKinematics kinematics, std::vector<GripperPart> parts,
                         double max_opening)
    : kinematics_(std::move(kinematics)), parts_(std::move(parts)), max_opening_(max_opening) {
  if (parts_.empty()) throw std::invalid_argument("the gripper has no collision geometry");
  if (max_opening_ == 0) max_opening_ = kinematics_.max_opening();
  if (!(max_opening_ > kinematics_.min_opening()) ||
      max_opening_ > kinematics_.max_opening() + 1e-9) {
    std::ostringstream m;
    m << "max_opening " << max_opening_ << " m is outside the opening range the joints reach, ["
      << kinematics_.min_opening() << ", " << kinematics_.max_opening() << "] m";
    throw std::invalid_argument(m.str());
  }
  for (const GripperPart& part : parts_) {
    if (part.link < 0 || part.link >= static_cast<int>(kinematics_.links().size())) {
      throw std::invalid_argument(part.name + " is on no link of the gripper");
    }
    const MeshReport report = AnalyseMesh(part.mesh_L);
    if (!report.closed || report.nonmanifold_edges > 0) {
      std::ostringstream m;
      m << part.name << " is not a closed surface (" << report.boundary_edges << " boundary and "
        << report.nonmanifold_edges
        << " non-manifold edges), so its inside is undefined; give a closed collision mesh";
      throw std::invalid_argument(m.str());
    }
  }
  CheckMeshPlausible(AnalyseMesh(Mesh(max_opening_)), MeshRole::kGripper, "the gripper");
}

std::vector<Eigen::Isometry3d> MeshGripper::PartPoses(double width) const {
  if (width > max_opening_ + 1e-9) {
    std::ostringstream m;
    m << "grasp width " << width << " m is wider than the gripper's max_opening " << max_opening_
      << " m";
    throw std::invalid_argument(m.str());
  }
  const std::vector<Eigen::Isometry3d> X_GL = kinematics_.LinkPosesInGripperFrame(width);
  std::vector<Eigen::Isometry3d> X_GP;
  X_GP.reserve(parts_.size());
  for (const GripperPart& part : parts_) X_GP.push_back(X_GL[part.link]);
  return X_GP;
}

TriangleMesh MeshGripper::Mesh(double width) const {
  const std::vector<Eigen::Isometry3d> X_GP = PartPoses(width);
  TriangleMesh mesh;
  for (size_t i = 0; i < parts_.size(); ++i) mesh.Append(parts_[i].mesh_L.Transformed(X_GP[i]));
  return mesh;
}

MeshGripper MeshListGripper(const std::vector<GripperMeshSpec>& meshes, double max_opening) {
  if (!(max_opening > 0) || !std::isfinite(max_opening)) {
    throw std::invalid_argument("gripper max_opening must be a positive length in metres, got " +
                                std::to_string(max_opening));
  }
  // Palm (the root and G), and one link per jaw on a prismatic joint that follows half the
  // opening: the pads, at the jaws' origins, are then exactly q apart.
  std::vector<GripperKinematics::Link> links = {{"palm", -1}, {"left", 0}, {"right", 1}};
  GripperJoint left{"left_jaw",
                    GripperJoint::Type::kPrismatic,
                    0,
                    1,
                    Eigen::Isometry3d::Identity(),
                    Eigen::Vector3d::UnitY(),
                    0.5,
                    0};
  GripperJoint right = left;
  right.name = "right_jaw", right.child_link = 2, right.axis = -Eigen::Vector3d::UnitY();
  GripperKinematics kinematics(links, {left, right}, 0, max_opening, {1, {0, 0, 0}}, {2, {0, 0, 0}},
                               0, Eigen::Isometry3d::Identity());
  std::vector<GripperPart> parts;
  for (const GripperMeshSpec& spec : meshes) {
    if (!(spec.scale > 0) || !std::isfinite(spec.scale)) {
      throw std::invalid_argument("gripper mesh " + spec.path + ": scale must be positive, got " +
                                  std::to_string(spec.scale));
    }
    const int link = spec.moves_with == GripperSide::kPalm   ? 0
                     : spec.moves_with == GripperSide::kLeft ? 1
                                                             : 2;
    parts.push_back({"gripper mesh " + spec.path, link, spec.moves_with,
                     LoadMesh(spec.path).Scaled(spec.scale).Transformed(spec.X_GM)});
  }
  return MeshGripper(std::move(kinematics), std::move(parts), max_opening);
}

}  // namespace placegrasp
