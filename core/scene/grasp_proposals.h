#pragma once

#include <vector>

#include "core/grasps/grasp.h"
#include "core/grasps/multiview_detector.h"
#include "core/grasps/part_labels.h"
#include "core/scene/scene.h"

namespace placegrasp {

/// True when a bare mesh looks like a mug: an open container about its estimated revolution
/// axis (EstimateMugFrame), i.e. a ray down the axis from above the top first meets the object
/// deeper than half the height. Solid parts such as connectors do not, nor meshes too coarse
/// for the estimate (a box of 12 triangles).
bool LooksLikeMug(const TriangleMesh& mesh_O);

/// The frame a mug's labels use: the scene's stated `mug_frame`, else the procedural mug's exact
/// frame, else the estimate from the mesh.
MugFrame MugFrameOf(const SceneObject& object);

/// Sets `part` on every grasp that has none, from the TCP or approach in the object frame at
/// x0: MugPart for mugs, ConnectorPart for connectors (insertion_axis_O); nothing for other
/// objects.
void LabelGraspParts(const SceneObject& object, std::vector<Grasp>* grasps);

/// The grasp candidates a source asks for, part-labelled: the file (any ImportGrasps format), or
/// the antipodal sampler or the multi-view detector run on the object at x0.
/// @throws std::invalid_argument from the importer or the detector's options, or when a detector
/// is asked to run on an object mesh that is not closed.
/// `report`, when given, receives the multi-view detector's per-view account (empty otherwise).
std::vector<Grasp> ProposeGrasps(const SceneObject& object, const GripperGeometry& gripper,
                                 const GraspSource& source, MultiviewReport* report = nullptr);

/// The scene's grasp candidates: ProposeGrasps with the scene's object, gripper and source.
std::vector<Grasp> CandidateGrasps(const Scene& scene);

}  // namespace placegrasp
