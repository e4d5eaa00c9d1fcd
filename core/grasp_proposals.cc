#include "core/grasp_proposals.h"

#include <stdexcept>

#include "core/antipodal_sampler.h"
#include "core/grasp_importers.h"
#include "core/mesh_sdf.h"
#include "core/multiview_detector.h"

namespace placegrasp {

bool LooksLikeMug(const TriangleMesh& mesh_O) {
  MugFrame frame;
  try {
    frame = EstimateMugFrame(mesh_O);
  } catch (const std::invalid_argument&) {
    return false;  // no surface to estimate a revolution body from: not a mug
  }
  const double above = 0.1 * frame.height;
  const Eigen::Vector3d start = frame.base + (frame.height + above) * frame.axis;
  const MeshSdf object(mesh_O, "the object mesh");
  const auto hit = object.FirstHit(start, -frame.axis, 2 * frame.height + above);
  return !hit || hit->distance > above + 0.5 * frame.height;
}

MugFrame MugFrameOf(const SceneObject& object) {
  if (object.mug_frame) return *object.mug_frame;
  if (object.procedural_mug) return ProceduralMugFrame(*object.procedural_mug);
  return EstimateMugFrame(object.mesh_O);
}

void LabelGraspParts(const SceneObject& object, std::vector<Grasp>* grasps) {
  if (object.kind == ObjectKind::kNone) return;
  const Eigen::Isometry3d X_O0W = object.X_WO0.inverse();
  const MugFrame mug = object.kind == ObjectKind::kMug ? MugFrameOf(object) : MugFrame{};
  for (Grasp& g : *grasps) {
    if (!g.part.empty()) continue;
    const Eigen::Isometry3d X_OG = X_O0W * g.X_WG;
    g.part = object.kind == ObjectKind::kMug
                 ? MugPart(mug, X_OG.translation())
                 : ConnectorPart(X_OG.linear().col(2), object.insertion_axis_O);
  }
}

std::vector<Grasp> ProposeGrasps(const SceneObject& object, const GripperGeometry& gripper,
                                 const GraspSource& source, double sample_spacing,
                                 MultiviewReport* report) {
  std::vector<Grasp> grasps;
  if (!source.file.empty()) {
    grasps = ImportGrasps(source.file, object.X_WO0, gripper);
  } else if (source.detector == "antipodal") {
    AntipodalOptions options;
    options.count = source.count;
    options.seed = source.seed;
    options.friction = source.friction;
    options.sample_spacing = sample_spacing;
    grasps = SampleAntipodalGrasps(object.mesh_O, object.X_WO0, gripper, options);
  } else if (source.detector == "multiview") {
    MultiviewOptions options;
    options.count = source.count;
    options.seed = source.seed;
    options.friction = source.friction;
    options.views = source.views;
    grasps = DetectMultiviewGrasps(object.mesh_O, object.X_WO0, gripper, options, report);
  } else {
    throw std::invalid_argument("unknown grasp detector '" + source.detector +
                                "'; use antipodal or multiview");
  }
  LabelGraspParts(object, &grasps);
  return grasps;
}

std::vector<Grasp> CandidateGrasps(const Scene& scene) {
  return ProposeGrasps(scene.object, scene.gripper, scene.grasps, scene.sdf.sample_spacing);
}

}  // namespace placegrasp
