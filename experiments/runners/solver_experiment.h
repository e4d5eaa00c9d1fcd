#pragma once

#include <string>
#include <vector>

namespace placegrasp {

/// A solver-comparison experiment (experiments/configs/solver_comparison.yaml):
///
///   experiment: solver_comparison
///   scenes: [{task: mug-hanging} | {file: scene.yaml}, ...]   # files relative to the config
///   methods: [discrete, ipopt, ...]
///   discrete_step_scales: [2, 1, 0.5]   # the discrete search at these multiples of the steps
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

/// Runs every method at every setting on every scene against one reference per scene and
/// writes, all together or not at all, out_dir/summary.csv (one row per scene × method ×
/// setting), out_dir/per_grasp.csv and out_dir/manifest.json (commit, seeds, options, machine,
/// per-scene reference, skipped scenes with the reason). A scene file whose meshes are missing
/// is skipped with its error in the manifest; every other error stops the run. One progress
/// line per run goes to stdout (above the progress bar when `progress`).
void RunSolverExperiment(const SolverExperimentConfig& config, const std::string& out_dir,
                         const std::string& commit, bool progress);

}  // namespace placegrasp
