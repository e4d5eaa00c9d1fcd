#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/runners/paper_config.h"
#include "experiments/shards/sharded_experiment.h"

namespace placegrasp {

/// Tables I–III of the paper, measured, as shards of task × meshes × scenario: per scenario,
/// the ground truth of every candidate (ClearanceOracle), every method's feasibility and
/// executed top-k, and the ablation over placing sets. Its tables: success.csv (Table I: task
/// success and success under execution noise), recall.csv (Table II: recall over Vanilla's
/// executed grasps and over every candidate), ablation.csv (Table III), per_grasp.csv (truth
/// and every method's decision) and timings.csv (the oracle's and every method's seconds).
std::unique_ptr<ShardedExperiment> PaperExperiment(const PaperExperimentConfig& config);

/// The sweep, with the same shards over the sweep's meshes: every sweep method at every
/// d_safe × step scale on the same scenarios and truth (sweep.csv, timings.csv).
std::unique_ptr<ShardedExperiment> SweepExperiment(const PaperExperimentConfig& config);

}  // namespace placegrasp
