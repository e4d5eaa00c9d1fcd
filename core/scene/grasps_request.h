#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/grasps/grasp.h"
#include "core/grasps/multiview_detector.h"
#include "core/scene/scene.h"

namespace placegrasp {

/// What `placegrasp grasps` (and Python's `propose_grasps`) asks for: candidates on a scene's
/// object, or on a bare mesh (frame O = world), with the scene's grasp source overridden where
/// a field is set. Field names are the front ends' own (an InvalidField names one).
struct GraspsRequest {
  std::string input;                    ///< a scene file (.yaml, .yml) or an object mesh
  std::optional<std::string> detector;  ///< antipodal | multiview
  std::optional<int> count, views;
  std::optional<long> seed;
  std::optional<double> friction;
  std::string kind = "auto";           ///< part labels: auto | mug | connector | none
  std::optional<std::string> gripper;  ///< mesh input: gripper preset (generic)
  std::optional<double> scale;         ///< mesh input: scale applied to the vertices (1)
  bool progress = false;
  /// @throws InvalidField naming the field out of range, or a mesh-input field given with a
  /// scene file (the scene names its own gripper and scale).
  void Validate() const;
};

/// The proposed candidates with an independent antipodal check of each on the exact mesh.
struct GraspsRun {
  Scene scene;  ///< the scene (or the mesh as a scene's object) with the source applied
  std::vector<Grasp> grasps;
  MultiviewReport report;             ///< per view, for the multiview detector
  std::vector<std::string> verdicts;  ///< CheckAntipodal's reason per grasp ("ok", ...)
  std::map<std::string, int> by_source, by_part, by_verdict;
};

/// Loads the input, proposes the candidates and checks each on the exact object mesh.
/// @throws std::invalid_argument for an invalid request or input.
GraspsRun ProposeGrasps(const GraspsRequest& request);

}  // namespace placegrasp
