#include "core/exact_clearance.h"

#include <fcl/fcl.h>

#include <limits>

#include "core/environment.h"

namespace placegrasp {

struct ExactClearance::Impl {
  struct Part {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    fcl::Transform3d X_WP;
    std::shared_ptr<const SignedDistanceField> solid;  // meshes only: for the inside test
  };
  std::vector<Part> parts;
};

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
      case EnvironmentPart::Shape::kMesh: {
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Triangle> triangles;
        for (const auto& f : part.mesh.faces) triangles.emplace_back(f[0], f[1], f[2]);
        model->beginModel();
        model->addSubModel(part.mesh.vertices, triangles);
        model->endModel();
        p.geometry = model;
        p.solid = PartField(part);
        break;
      }
    }
    impl_->parts.push_back(p);
  }
}

ExactClearance::~ExactClearance() = default;

double ExactClearance::Distance(const GripperModel& gripper, double width,
                                const Eigen::Isometry3d& X_WG) const {
  double best = std::numeric_limits<double>::infinity();
  for (const GripperBox& box : gripper.Boxes(width)) {
    const fcl::Transform3d X_WB = X_WG * box.X_GB;
    const fcl::CollisionObjectd box_object(std::make_shared<fcl::Boxd>(box.size), X_WB);
    for (const Impl::Part& part : impl_->parts) {
      if (part.solid && part.solid->Distance(X_WB.translation()) < 0) return 0.0;
      const fcl::CollisionObjectd part_object(part.geometry, part.X_WP);
      fcl::CollisionRequestd collision_request;
      collision_request.gjk_solver_type = fcl::GST_INDEP;
      fcl::CollisionResultd collision_result;
      if (fcl::collide(&box_object, &part_object, collision_request, collision_result) > 0) {
        return 0.0;
      }
      fcl::DistanceRequestd request;
      request.gjk_solver_type = fcl::GST_INDEP;
      fcl::DistanceResultd result;
      fcl::distance(&box_object, &part_object, request, result);
      best = std::min(best, std::max(0.0, result.min_distance));
    }
  }
  return best;
}

}  // namespace placegrasp
