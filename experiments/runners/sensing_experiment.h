#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/fixtures/task_scenarios.h"
#include "experiments/shards/sharded_experiment.h"

namespace placegrasp {

/// The sensing experiment's config (experiments/configs/sensing.yaml, `experiment: sensing`).
struct SensingExperimentConfig {
  std::string path;
  /// Built-in tasks and paper tasks' first scenarios, procedural or on the shared meshes
  /// ("mug-hanging", "paper:mug-placing", "real:mug-hanging", ...).
  std::vector<std::string> tasks;
  /// For "real:" tasks: ReadRealMeshSources of the config (its `data:` key).
  RealMeshSources real;
  std::vector<double> noise_levels;
  std::vector<double> voxels;         ///< TSDF voxels [m]
  std::vector<double> poisson_cells;  ///< Poisson cells [m]; default: the voxels
  std::vector<int> cameras;
  std::vector<std::string> methods;                   ///< tsdf, poisson-cholmod, poisson-iterative
  std::vector<std::string> modes = {"conservative"};  ///< clearance modes (and nominal)
  int grasps = 100;
  int seed = 0;
};

/// @throws std::invalid_argument "FILE:LINE: KEY: what" for unknown keys and bad values.
SensingExperimentConfig LoadSensingExperimentConfig(const std::string& path);

/// For every task, camera count, noise level, method and voxel size (one shard each): films
/// the scene (scene_sensing.h), builds the sensed field, filters the same grasps in every mode
/// as on the true meshes and compares the decisions. Its tables: sensing.csv (one row per run:
/// agreement, false feasible, missed, field sizes; a build that fails leaves its row empty
/// after the settings and its error in the manifest's failed_builds) and timings.csv (build,
/// Poisson solve and grid seconds per run).
std::unique_ptr<ShardedExperiment> SensingExperiment(const SensingExperimentConfig& config);

}  // namespace placegrasp
