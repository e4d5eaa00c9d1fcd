#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/shards/sharded_experiment.h"

namespace placegrasp {

/// A solver-comparison experiment (experiments/configs/solver_comparison.yaml):
///
///   experiment: solver_comparison
///   scenes: [{task: mug-hanging} | {file: scene.yaml}, ...]   # files relative to the config
///   methods: [discrete, ipopt, ...]
///   discrete_step_scales: [2, 1, 0.5]   # the discrete search (and bnb's resolution) at these
///                                       # multiples of the steps
///   tolerances: [1e-3, 1e-6]           # every continuous method at each
///   reference_refinement: 10           # the reference: discrete at steps / this
///   max_seconds: 2.0                   # per grasp
///   max_iterations: 200
struct SolverExperimentConfig {
  std::string path;
  struct SceneEntry {
    std::string task, file;  ///< exactly one is set
  };
  std::vector<SceneEntry> scenes;
  std::vector<std::string> methods;
  std::vector<double> discrete_step_scales = {2, 1, 0.5};
  std::vector<double> tolerances = {1e-3, 1e-6};
  double reference_refinement = 10;
  double max_seconds = 2.0;
  int max_iterations = 200;
};

/// @throws std::invalid_argument naming the file, line and key for anything wrong.
SolverExperimentConfig LoadSolverExperimentConfig(const std::string& path);

/// Every method at every setting on every scene against one reference per scene, as shards of
/// scene × method (each runs its scene's reference itself). Its tables: summary.csv (one row per
/// scene × method × setting), per_grasp.csv and timings.csv (each shard's reference search);
/// the manifest lists per-scene references and skipped scenes with the reason. A scene file
/// whose meshes are missing is skipped; every other error fails its shards.
std::unique_ptr<ShardedExperiment> SolverExperiment(const SolverExperimentConfig& config);

}  // namespace placegrasp
