#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/shards/sharded_experiment.h"

namespace placegrasp {

/// The experiment a config names by its `experiment:` key (paper_tables, solver_comparison,
/// sensing), or the sweep of a paper_tables config when `sweep`.
/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong" for a bad config.
std::unique_ptr<ShardedExperiment> LoadExperiment(const std::string& config, bool sweep = false);

/// Runs every shard of the config's experiment in this process, skipping those already in
/// out_dir/shards, and merges; returns the names of the files written to out_dir, all together
/// or not at all. `progress` draws a progress bar on stderr when it is a terminal.
std::vector<std::string> RunExperiment(const std::string& config, const std::string& out_dir,
                                       const std::string& commit, bool progress);

}  // namespace placegrasp
