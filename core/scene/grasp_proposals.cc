#include "core/scene/grasp_proposals.h"

#include <stdexcept>

#include "core/geometry/mesh_report.h"
#include "core/grasps/antipodal_sampler.h"
#include "core/grasps/grasp_importers.h"
#include "core/grasps/held_grasp.h"
#include "core/grasps/multiview_detector.h"
#include "core/sdf/mesh_sdf.h"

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
  const MugFrame mug = object.kind == ObjectKind::kMug ? MugFrameOf(object) : MugFrame{};
  for (Grasp& g : *grasps) {
    if (!g.part.empty()) continue;
    const Eigen::Isometry3d X_OG = HeldGrasp(object.X_WO0, g.X_WG).X_OG();
    g.part = object.kind == ObjectKind::kMug
                 ? MugPart(mug, X_OG.translation())
                 : ConnectorPart(X_OG.linear().col(2), object.insertion_axis_O);
  }
}

std::vector<Grasp> ProposeGrasps(const SceneObject& object, const GripperGeometry& gripper,
                                 const GraspSource& source, MultiviewReport* report) {
  std::vector<Grasp> grasps;
  if (source.file.empty()) {
    // Contacts and penetration need an inside, which only a closed surface has.
    const MeshReport report = AnalyseMesh(object.mesh_O);
    if (!report.closed) {
      throw std::invalid_argument(
          "the object mesh" + (object.mesh_path.empty() ? "" : " '" + object.mesh_path + "'") +
          " is not closed (" + std::to_string(report.boundary_edges) +
          " boundary edges), so grasp contacts are undefined; close its holes, or give grasps "
          "from a file");
    }
  }
  if (!source.file.empty()) {
    grasps = ImportGrasps(source.file, object.X_WO0, gripper);
    if (grasps.empty()) {  // a failed detector run upstream, not a scene with nothing to pick
      throw std::invalid_argument("grasps file '" + source.file +
                                  "' holds no grasps; give a file with at least one grasp, or "
                                  "drop grasps.file to propose grasps with a detector");
    }
  } else if (source.detector == "antipodal") {
    AntipodalOptions options;
    options.count = source.count;
    options.seed = source.seed;
    options.friction = source.friction;
    grasps = SampleAntipodalGrasps(object.mesh_O, object.X_WO0, gripper, options);
  } else if (source.detector == "multiview") {
    MultiviewOptions options;
    options.count = source.count;
    options.seed = source.seed;
    options.friction = source.friction;
    options.views = source.views;
    if (object.sensors.views.empty()) {
      grasps = DetectMultiviewGrasps(object.mesh_O, object.X_WO0, gripper, options, report);
    } else {  // a sensed object: its own depth images, checked against its reconstruction
      const MeshSdf object_O(object.mesh_O, "the reconstructed object");
      grasps = DetectGraspsInViewsOfMesh(object.sensors.views, object.sensors.view_names, object_O,
                                         object.X_WO0, gripper, options, report);
    }
  } else {
    throw std::invalid_argument("unknown grasp detector '" + source.detector +
                                "'; use antipodal or multiview");
  }
  LabelGraspParts(object, &grasps);
  return grasps;
}

std::vector<Grasp> CandidateGrasps(const Scene& scene) {
  return ProposeGrasps(scene.object, scene.gripper, scene.grasps);
}

}  // namespace placegrasp
