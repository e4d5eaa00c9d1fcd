#include "core/scene/grasps_request.h"

#include <tbb/parallel_for.h>

#include <filesystem>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_report.h"
#include "core/grasps/antipodal_check.h"
#include "core/grasps/held_grasp.h"
#include "core/scene/grasp_proposals.h"
#include "core/sdf/mesh_sdf.h"
#include "core/util/invalid_field.h"

namespace placegrasp {
namespace {

bool IsSceneFile(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  return extension == ".yaml" || extension == ".yml";
}

ObjectKind KindOption(const std::string& kind, const TriangleMesh& mesh) {
  if (kind == "auto") return LooksLikeMug(mesh) ? ObjectKind::kMug : ObjectKind::kNone;
  try {
    return ObjectKindFromString(kind);
  } catch (const std::invalid_argument&) {
    throw InvalidField("kind",
                       "'" + kind + "' is unknown; use auto, " + NameList(kObjectKindNames));
  }
}

}  // namespace

void GraspsRequest::Validate() const {
  if (count && (*count < 1 || *count > 1000000)) {
    throw InvalidField("count", "must be between 1 and 1000000");
  }
  if (seed && *seed < 0) throw InvalidField("seed", "must be ≥ 0");
  if (friction) RequirePositive(*friction, "friction");
  if (views && detector && *detector != "multiview") {
    throw InvalidField("views", "applies to --detector multiview only");
  }
  if (scale) RequirePositive(*scale, "scale");
  if (IsSceneFile(input)) {
    if (scale) {
      throw InvalidField("scale", "applies to a mesh input only; a scene sets object.scale");
    }
    if (gripper) {
      throw InvalidField("gripper", "applies to a mesh input only; a scene sets gripper");
    }
  }
}

GraspsRun ProposeGrasps(const GraspsRequest& request) {
  request.Validate();
  GraspsRun out;
  Scene& scene = out.scene;
  const bool scene_file = IsSceneFile(request.input);
  if (scene_file) {
    scene = LoadScene(request.input, request.progress);
  } else {
    scene.object.mesh_O = LoadMesh(request.input).Scaled(request.scale.value_or(1.0));
    CheckMeshPlausible(AnalyseMesh(scene.object.mesh_O), MeshRole::kObject,
                       "object mesh '" + request.input + "'");
    scene.object.mesh_path = request.input;
    scene.gripper = GripperGeometry::FromPreset(request.gripper.value_or("generic"));
    scene.grasps.detector = "multiview";
  }
  if (request.kind != "auto" || !scene_file) {
    scene.object.kind = KindOption(request.kind, scene.object.mesh_O);
  }
  GraspSource& source = scene.grasps;
  if (request.detector) source.file.clear(), source.detector = *request.detector;
  if (request.count) source.count = *request.count;
  if (request.seed) source.seed = static_cast<std::uint64_t>(*request.seed);
  if (request.friction) source.friction = *request.friction;
  if (request.views) source.views = *request.views;
  out.grasps = ProposeGrasps(scene.object, scene.gripper, source, &out.report);

  // The independent check on the exact mesh, and what came from where.
  const MeshSdf object(scene.object.mesh_O, "the object mesh");
  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  AntipodalCheckOptions check;
  check.friction = source.friction;
  out.verdicts.resize(out.grasps.size());
  tbb::parallel_for(size_t{0}, out.grasps.size(), [&](size_t i) {
    const Grasp& g = out.grasps[i];
    const HeldGrasp held(scene.object.X_WO0, g.X_WG);
    out.verdicts[i] = CheckAntipodal(object, gripper, held.X_OG(), g.width, check).reason;
  });
  for (const Grasp& g : out.grasps) {
    ++out.by_source[g.source];
    ++out.by_part[g.part.empty() ? "-" : g.part];
  }
  for (const std::string& v : out.verdicts) ++out.by_verdict[v];
  return out;
}

}  // namespace placegrasp
