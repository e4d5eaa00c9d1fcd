#include "core/sdf/environment.h"

#include <stdexcept>

#include "core/geometry/procedural_meshes.h"
#include "core/sdf/composite_sdf.h"
#include "core/sdf/mesh_sdf.h"
#include "core/sdf/primitive_sdf.h"
#include "core/util/disjoint_sets.h"

namespace placegrasp {
namespace {

// One vertex index per vertex-connected component of the mesh.
std::vector<int> ComponentVertices(const TriangleMesh& mesh) {
  DisjointSets components(mesh.vertices.size());
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) used[f[k]] = true;
    components.Join(f[1], f[0]);
    components.Join(f[2], f[0]);
  }
  std::vector<int> out;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (used[i] && components.Find(i) == i) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace

std::shared_ptr<const SignedDistanceField> PartField(const EnvironmentPart& part) {
  std::shared_ptr<const SignedDistanceField> local;
  switch (part.shape) {
    case EnvironmentPart::Shape::kBox:
      local = std::make_shared<BoxSdf>(part.size);
      break;
    case EnvironmentPart::Shape::kSphere:
      local = std::make_shared<SphereSdf>(part.radius);
      break;
    case EnvironmentPart::Shape::kCylinder:
      local = std::make_shared<CylinderSdf>(part.radius, part.length);
      break;
    case EnvironmentPart::Shape::kCapsule:
      local = std::make_shared<CapsuleSdf>(part.radius, part.length);
      break;
    case EnvironmentPart::Shape::kMesh:
      // Built in world so the CGAL tree answers without a transform per query.
      return std::make_shared<MeshSdf>(part.mesh.Transformed(part.X_WP),
                                       part.name + " (" + part.mesh_path + ")");
    case EnvironmentPart::Shape::kField:
      if (!part.field) throw std::logic_error("a field part has no field");
      return part.X_WP.isApprox(Eigen::Isometry3d::Identity())
                 ? part.field
                 : std::make_shared<PosedSdf>(part.field, part.X_WP);
  }
  return std::make_shared<PosedSdf>(local, part.X_WP);
}

std::vector<Eigen::Vector3d> RepresentativePoints(const EnvironmentPart& part) {
  if (part.shape == EnvironmentPart::Shape::kField) {
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& p : part.field_pieces) points.push_back(part.X_WP * p);
    return points;
  }
  if (part.shape != EnvironmentPart::Shape::kMesh) return {part.X_WP.translation()};
  std::vector<Eigen::Vector3d> points;
  for (int v : ComponentVertices(part.mesh)) points.push_back(part.X_WP * part.mesh.vertices[v]);
  return points;
}

Environment::Environment(std::vector<EnvironmentPart> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw std::invalid_argument("the environment has no parts");
  std::vector<std::shared_ptr<const SignedDistanceField>> fields;
  for (const EnvironmentPart& part : parts_) {
    fields.push_back(PartField(part));
    for (const Eigen::Vector3d& p : RepresentativePoints(part)) representatives_.push_back(p);
  }
  field_ = fields.size() == 1 ? fields.front() : std::make_shared<UnionSdf>(std::move(fields));
}

TriangleMesh EnvironmentPart::WorldMesh() const {
  TriangleMesh local;
  switch (shape) {
    case Shape::kBox:
      local = BoxMesh(size);
      break;
    case Shape::kSphere:
      local = SphereMesh(radius);
      break;
    case Shape::kCylinder:
      local = CylinderMesh(radius, length);
      break;
    case Shape::kCapsule:
      local = CapsuleMesh(radius, length);
      break;
    case Shape::kMesh:
    case Shape::kField:
      local = mesh;
      break;
  }
  return local.Transformed(X_WP);
}

}  // namespace placegrasp
