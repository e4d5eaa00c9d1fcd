#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.h"

namespace placegrasp {

/// The paper's three tasks: mug-hanging, mug-placing, connector-insertion.
std::vector<std::string> PaperTaskNames();

/// The placing sets of the paper's Figure 5: the linear factor alone (L), the rotation alone
/// (R), their product (LxR), and `demo`: a few demonstrated placing poses with noise, our
/// stand-in for the R-NDF predictions the paper uses (we have no learned model).
enum class PlacingSetKind { kLinear, kRotation, kProduct, kDemonstrations };
/// "L", "R", "LxR", "demo".
const char* ToString(PlacingSetKind kind);
/// @throws std::invalid_argument for another name, listing the four.
PlacingSetKind PlacingSetKindFromString(const std::string& name);

/// One seeded scenario of a task: the scene (object at x0, environment, the LxR placing set,
/// gripper, grasp source), the two factors of its set, and the straight last leg of the placing
/// motion, along which the object and the gripper move together into x_f.
///
/// Every scene is procedural. Its nominal placement leaves the object 1 mm from its support
/// (the peg under the handle, the shelf floor, the socket), and the set's factors keep that
/// gap: sliding along and turning about the peg; sliding across the compartment and turning
/// about the lying mug's axis; lifting along and turning about the insertion axis.
struct TaskScenario {
  std::string task;
  int index = 0;
  std::uint64_t seed = 0;
  Scene scene;
  PlacingFactor linear, rotation;  ///< applied as linear · rotation · nominal
  Eigen::Isometry3d nominal = Eigen::Isometry3d::Identity();
  Eigen::Vector3d approach_W = -Eigen::Vector3d::UnitZ();  ///< unit: the last leg's direction
  double approach_distance = 0.05;                         ///< its length [m]
  std::string description;  ///< one line: what varies in this scenario
};

/// Where the real-mesh variants find their meshes: the shared data folder (its meshes/ as in
/// SOURCES.md) and the hanging scene file (experiments/configs/ycb_mug_ndf_rack.yaml).
struct RealMeshSources {
  std::string data_dir;
  std::string hanging_scene;
};

/// Scenario `index` ≥ 0 of `task`, the same for the same (task, index, seed). Mug-hanging: the
/// mug's pose on the table, the rack's place, tilt and turn, other mugs hanging on the other
/// pegs at varying poses. Mug-placing: the mug's pose, the shelf's place, turn and compartment
/// height, the lying mug's handle angle, other objects in the compartments. Connector-
/// insertion: the connector in a holder on the table, the case's place, and the components
/// around the socket. `grasp_count` antipodal candidates are drawn with the scenario's seed.
///
/// With `real`, the real-mesh variant: the YCB mug on the NDF rack (the hanging scene file and
/// its grasp detector, the rack turned about its post, the mug turned in place); a Google Scanned
/// Objects mug laid on the NDF shelf's board (the shelf's place and turn, the handle's angle); the
/// IsaacGym Factory 8 mm round peg, standing in one Factory hole block on the table and inserted
/// into another among components in the case.
/// @throws std::invalid_argument for an unknown task (listing the three), a negative index, or
/// a missing or unusable mesh (naming the file).
TaskScenario MakeTaskScenario(const std::string& task, int index, std::uint64_t seed,
                              int grasp_count = 100, const RealMeshSources* real = nullptr);

/// The scenario's S_f of the given kind. `demo`: `demonstrations` poses drawn uniformly in LxR,
/// each moved by Gaussian noise (σ_translation [m] per world axis, then σ_rotation [rad] per
/// axis of a rotation vector about the object's origin), seeded by the scenario.
PlacingSet ScenarioPlacingSet(const TaskScenario& scenario, PlacingSetKind kind,
                              int demonstrations = 5, double sigma_translation = 0.002,
                              double sigma_rotation = 0.02);

}  // namespace placegrasp
