#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/io/yaml_reader.h"
#include "core/util/enum_names.h"
#include "experiments/evaluation/clearance_oracle.h"
#include "experiments/fixtures/perceived_task.h"
#include "experiments/fixtures/task_scenarios.h"
#include "experiments/runners/method_runs.h"
#include "sim/physics_settings.h"

namespace placegrasp {

/// The paper's protocol on physics trials (`experiment: paper_trials`; README "The paper's
/// protocol on trials"), its `trials:` block:
///
///   trials:
///     grasp_seeds: 3          # candidate sets per scenario (the scenario's grasp seed + k)
///     placements: 3           # K: the exact search's placements a candidate is tried at;
///                             # 0: no truth trials (achievable reads 0, recall stays empty)
///     perception: [perfect, sensed]
///     object_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}  # x0's estimate [m, rad]
///     target_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}  # the target frame's
///     sensing: {cameras: 2, noise: 1, voxel: 0.004}                     # the TSDF of `sensed`
///     in_hand_noise: {tasks: [connector-insertion], sigma_translation: [0, 0.0005, 0.001, 0.002]}
///                             # tasks: [] for none; likewise ablation_tasks: []
///     discrete_step_scales: [0.5, 2]  # more rows: the discrete search at other steps (none)
///     discrete_placement_orders: [nominal-outward]  # more rows: other witness orders (none)
///     bootstrap: {resamples: 2000, seed: 1}
struct TrialProtocol {
  int grasp_seeds = 3;
  int placements = 3;
  std::vector<Perception> perception = {Perception::kPerfect, Perception::kSensed};
  PerceptionSettings settings;  ///< defaults: ArTag-like 2 mm and 1°, two cameras, 4 mm TSDF
  std::vector<std::string> noise_tasks = {"connector-insertion"};
  std::vector<double> in_hand_noise = {0, 0.0005, 0.001, 0.002};  ///< x0's σ [m], alone
  /// The discrete search again at these multiples of the set's steps, each its own method row
  /// ("discrete step_x2"): the solvers against the discrete search at several costs.
  std::vector<double> discrete_step_scales;
  /// The discrete search again in these orders (placement_order.h), each its own method row
  /// ("discrete nominal-outward"): the same grasps executed at another clear placement.
  std::vector<PlacementOrder> discrete_placement_orders;
  int resamples = 2000;
  std::uint64_t bootstrap_seed = 1;
  PhysicsSettings physics;
  TrialProtocol();
};

/// The paper's experiment (experiments/configs/paper.yaml); every key is optional:
///
///   experiment: paper_tables
///   tasks: [mug-hanging, mug-placing, connector-insertion]
///   meshes: [procedural, real]  # real: the shared meshes (skipped with a line when absent)
///   data: ../../../shared/data  # relative to the config; and the real hanging scene:
///   real_hanging_scene: ycb_mug_ndf_rack.yaml
///   scenarios: 5            # per task
///   seed: 1                 # scenarios and grasps derive from it
///   prior_breaking: 0.25    # share of procedural hanging scenarios that break the human
///                           # prior (TaskScenario::breaks_prior)
///   grasps: 100             # antipodal candidates per scenario, or per task, and per
///                           # meshes within a task: {connector-insertion: 300} or
///                           # {connector-insertion: {procedural: 300, real: 600}} (the
///                           # others keep 100)
///   top_k: 12               # grasps each method executes per scenario
///   methods: [vanilla, sodg, discrete, ipopt, ..., hybrid]
///   max_seconds: 0.25       # continuous solvers, per grasp
///   ablation_tasks: [mug-hanging, mug-placing]
///   ablation_sets: [L, R, LxR, demo]   # the discrete method on each
///   oracle: {refinement: 10, motion_step: 0.002, pregrasp_distance: 0.1, friction: 0.5}
///   noise: {sigma_translation: 0.002, sigma_rotation: 0.02, draws: 20}
///   sweep: {d_safe: [0, 0.002, 0.005, 0.01, 0.015, 0.02], step_scales: [0.5, 1, 2],
///           methods: [discrete, hybrid], meshes: [procedural]}
struct PaperExperimentConfig {
  std::string path;
  std::string kind = "paper_tables";  ///< or paper_trials
  std::vector<std::string> tasks = PaperTaskNames();
  std::vector<std::string> meshes = {"procedural"};
  RealMeshSources real;  ///< defaults: ../../../shared/data and ycb_mug_ndf_rack.yaml beside it
  int scenarios = 5;
  std::uint64_t seed = 1;
  double prior_breaking = 0.25;
  int grasps = 100;
  /// A task's own counts, where `grasps` names it: by task (every meshes) or by "task/meshes".
  std::map<std::string, int> task_grasps;
  int GraspsFor(const std::string& task, const std::string& meshes) const {
    for (const std::string& key : {task + "/" + meshes, task}) {
      const auto it = task_grasps.find(key);
      if (it != task_grasps.end()) return it->second;
    }
    return grasps;
  }
  int top_k = 12;
  std::vector<std::string> methods;  ///< default: vanilla, sodg, then every solver name
  double max_seconds = 0.25;
  std::vector<std::string> ablation_tasks = {"mug-hanging", "mug-placing"};
  std::vector<PlacingSetKind> ablation_sets = {PlacingSetKind::kLinear, PlacingSetKind::kRotation,
                                               PlacingSetKind::kProduct,
                                               PlacingSetKind::kDemonstrations};
  OracleOptions oracle;
  double noise_translation = 0.002, noise_rotation = 0.02;
  int noise_draws = 20;
  std::vector<double> sweep_d_safe = {0, 0.002, 0.005, 0.01, 0.015, 0.02};
  std::vector<double> sweep_step_scales = {0.5, 1, 2};
  std::vector<std::string> sweep_methods = {"discrete", "hybrid"};
  std::vector<std::string> sweep_meshes = {"procedural"};
  TrialProtocol trials;  ///< paper_trials only
};

/// Each of the config's tasks with its candidates per scenario, for manifests.
nlohmann::json GraspCounts(const PaperExperimentConfig& c);

/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong" for anything wrong.
PaperExperimentConfig LoadPaperExperimentConfig(const std::string& path);

/// Where a config's real-mesh scenarios find their files: `../../../shared/data` and
/// `ycb_mug_ndf_rack.yaml` beside the config, the folder replaced by its `data:` key (relative
/// to the config).
RealMeshSources ReadRealMeshSources(const YamlReader& in);

/// The task × meshes combinations the config asks for; the real ones only when their files are
/// there (else `skipped["real"]` says which file is missing, and a line on stderr says so).
std::vector<std::pair<std::string, std::string>> PaperVariants(const PaperExperimentConfig& c,
                                                               nlohmann::json* skipped);

}  // namespace placegrasp
