#pragma once

#include <memory>

#include "experiments/runners/paper_config.h"
#include "experiments/shards/sharded_experiment.h"

namespace placegrasp {

/// The paper's protocol on physics trials (`experiment: paper_trials`; README "The paper's
/// protocol on trials"), as shards of task × meshes × scenario × grasp seed. In each shard:
/// - truth: every candidate whose pick the exact check clears is executed as a trial at up to
///   K placements of the exact search of the true L×R (best clearance first, until one
///   succeeds); a candidate is achievable when a trial succeeds;
/// - under each perception (perfect; sensed: TSDF environment and pose estimates; and, for the
///   in-hand noise tasks, x0's estimate at each σ), every method decides on the perceived scene
///   and executes its top-k by quality, each as a trial on the true scene with its witness x_f
///   (the baselines, which search none, with the perceived set's nominal placement);
/// - the ablation: the discrete method on each placing set, under each perception.
/// Tables: success.csv, recall.csv, ablation.csv, in_hand_noise.csv and quality.csv with
/// scenario-clustered 95 % bootstrap intervals and the paper's figures beside them;
/// per_grasp.csv, trials.csv and timings.csv.
std::unique_ptr<ShardedExperiment> PaperTrialsExperiment(const PaperExperimentConfig& config);

}  // namespace placegrasp
