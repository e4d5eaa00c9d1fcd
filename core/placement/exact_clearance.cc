#include "core/placement/exact_clearance.h"

#include <fcl/fcl.h>

#include <deque>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "core/geometry/mesh_report.h"
#include "core/sdf/environment.h"

namespace placegrasp {

namespace {

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> TriangleSoup(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  for (const auto& f : mesh.faces) triangles.emplace_back(f[0], f[1], f[2]);
  model->beginModel();
  model->addSubModel(mesh.vertices, triangles);
  model->endModel();
  return model;
}

bool Collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

// The distance between two disjoint objects (FCL may report small negatives near contact).
double Separation(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  fcl::distance(&a, &b, request, result);
  return std::max(0.0, result.min_distance);
}

}  // namespace

struct ExactClearance::Impl {
  struct Part {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    fcl::Transform3d X_WP;
    std::shared_ptr<const SignedDistanceField> solid;  // meshes only: for the inside test
  };
  std::vector<Part> parts;
  std::vector<Eigen::Vector3d> representative_points;  // one per connected piece, in world
  // Mesh grippers' part bodies, keyed by the gripper they were built from (kept alive here, so
  // that a key cannot be reused by another gripper).
  struct GripperBodies {
    std::shared_ptr<const MeshGripper> gripper;
    std::vector<std::unique_ptr<Body>> bodies;
  };
  mutable std::mutex mutex;
  mutable std::deque<GripperBodies> gripper_bodies;  // a deque: references stay valid
};

struct ExactClearance::Body::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> soup;
  std::unique_ptr<MeshSdf> solid;  // in the body's frame: the inside test
  Eigen::Vector3d vertex;          // one vertex, for the body-inside-a-part test
};

ExactClearance::Body::Body(const TriangleMesh& mesh, const std::string& what) : impl_(new Impl) {
  if (mesh.faces.empty()) throw std::invalid_argument(what + " has no triangles");
  const MeshReport report = AnalyseMesh(mesh);
  if (!report.closed) {
    throw std::invalid_argument(what + " is not closed (" + std::to_string(report.boundary_edges) +
                                " boundary edges), so its inside is undefined; close its holes");
  }
  impl_->soup = TriangleSoup(mesh);
  impl_->solid = std::make_unique<MeshSdf>(mesh, what);
  impl_->vertex = mesh.vertices.front();
}

ExactClearance::Body::~Body() = default;

const MeshSdf& ExactClearance::Body::solid() const { return *impl_->solid; }

ExactClearance::ExactClearance(const std::vector<EnvironmentPart>& parts) : impl_(new Impl) {
  for (const EnvironmentPart& part : parts) {
    Impl::Part p;
    p.X_WP = part.X_WP;
    switch (part.shape) {
      case EnvironmentPart::Shape::kBox:
        p.geometry = std::make_shared<fcl::Boxd>(part.size);
        break;
      case EnvironmentPart::Shape::kSphere:
        p.geometry = std::make_shared<fcl::Sphered>(part.radius);
        break;
      case EnvironmentPart::Shape::kCylinder:
        p.geometry = std::make_shared<fcl::Cylinderd>(part.radius, part.length);
        break;
      case EnvironmentPart::Shape::kCapsule:
        p.geometry = std::make_shared<fcl::Capsuled>(part.radius, part.length);
        break;
      case EnvironmentPart::Shape::kMesh:
      case EnvironmentPart::Shape::kField:  // its surface mesh bounds the same body
        p.geometry = TriangleSoup(part.mesh);
        p.solid = PartField(part);
        break;
    }
    impl_->parts.push_back(p);
    for (const Eigen::Vector3d& q : RepresentativePoints(part)) {
      impl_->representative_points.push_back(q);
    }
  }
}

ExactClearance::~ExactClearance() = default;

const std::vector<std::unique_ptr<ExactClearance::Body>>& ExactClearance::PartBodies(
    const GripperModel& gripper) const {
  const std::shared_ptr<const MeshGripper>& mesh = gripper.geometry().mesh;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (const Impl::GripperBodies& known : impl_->gripper_bodies) {
    if (known.gripper == mesh) return known.bodies;
  }
  Impl::GripperBodies built{mesh, {}};
  for (const GripperPart& part : mesh->parts()) {
    built.bodies.push_back(std::make_unique<Body>(part.mesh_L, part.name));
  }
  impl_->gripper_bodies.push_back(std::move(built));
  return impl_->gripper_bodies.back().bodies;
}

double ExactClearance::Distance(const GripperModel& gripper, double width,
                                const Eigen::Isometry3d& X_WG) const {
  if (gripper.is_mesh()) {
    const std::vector<std::unique_ptr<Body>>& bodies = PartBodies(gripper);
    const std::vector<GripperPiece> pieces = gripper.Pieces(width);
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < pieces.size(); ++i) {
      best = std::min(best, BodyDistance(*bodies[i], X_WG * pieces[i].X_GP));
      if (best == 0) return 0.0;
    }
    return best;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const GripperBox& box : gripper.Boxes(width)) {
    const fcl::Transform3d X_WB = X_WG * box.X_GB;
    const fcl::CollisionObjectd box_object(std::make_shared<fcl::Boxd>(box.size), X_WB);
    for (const Impl::Part& part : impl_->parts) {
      if (part.solid && part.solid->Distance(X_WB.translation()) < 0) return 0.0;
      const fcl::CollisionObjectd part_object(part.geometry, part.X_WP);
      if (Collide(box_object, part_object)) return 0.0;
      best = std::min(best, Separation(box_object, part_object));
    }
  }
  return best;
}

bool ExactClearance::GripperCollides(const GripperModel& gripper, double width,
                                     const Eigen::Isometry3d& X_WG) const {
  if (gripper.is_mesh()) {
    const std::vector<std::unique_ptr<Body>>& bodies = PartBodies(gripper);
    const std::vector<GripperPiece> pieces = gripper.Pieces(width);
    for (size_t i = 0; i < pieces.size(); ++i) {
      if (BodyCollides(*bodies[i], X_WG * pieces[i].X_GP)) return true;
    }
    return false;
  }
  for (const GripperBox& box : gripper.Boxes(width)) {
    const fcl::Transform3d X_WB = X_WG * box.X_GB;
    const fcl::CollisionObjectd box_object(std::make_shared<fcl::Boxd>(box.size), X_WB);
    for (const Impl::Part& part : impl_->parts) {
      if (part.solid && part.solid->Distance(X_WB.translation()) < 0) return true;
      if (Collide(box_object, fcl::CollisionObjectd(part.geometry, part.X_WP))) return true;
    }
  }
  return false;
}

bool ExactClearance::BodyCollides(const Body& body, const Eigen::Isometry3d& X_WB) const {
  const fcl::CollisionObjectd body_object(body.impl_->soup, fcl::Transform3d(X_WB));
  const Eigen::Vector3d vertex_W = X_WB * body.impl_->vertex;
  for (const Impl::Part& part : impl_->parts) {
    if (part.solid && part.solid->Distance(vertex_W) < 0) return true;
    if (Collide(body_object, fcl::CollisionObjectd(part.geometry, part.X_WP))) return true;
  }
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  for (const Eigen::Vector3d& p_W : impl_->representative_points) {
    if (body.impl_->solid->Distance(X_BW * p_W) < 0) return true;
  }
  return false;
}

double ExactClearance::BodyDistance(const Body& body, const Eigen::Isometry3d& X_WB) const {
  if (BodyCollides(body, X_WB)) return 0.0;
  const fcl::CollisionObjectd body_object(body.impl_->soup, fcl::Transform3d(X_WB));
  double best = std::numeric_limits<double>::infinity();
  for (const Impl::Part& part : impl_->parts) {
    best = std::min(best, Separation(body_object, fcl::CollisionObjectd(part.geometry, part.X_WP)));
  }
  return best;
}

}  // namespace placegrasp
