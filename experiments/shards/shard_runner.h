#pragma once

#include <functional>
#include <string>
#include <vector>

#include "experiments/shards/sharded_experiment.h"

namespace placegrasp {

/// Where and how the shards of one experiment run (DESIGN §10).
struct ShardRunOptions {
  std::string out_dir;             ///< tables here, shard files in out_dir/shards
  std::string commit = "unknown";  ///< recorded in every shard; a shard of another is stale
  int jobs = 1;                    ///< shards at a time, each in its own process when > 1
  bool progress = true;            ///< a progress bar over the shards on stderr
  /// The command line that runs one shard in a child process (`placegrasp experiment ...
  /// --shard ID`); needed when jobs > 1.
  std::function<std::vector<std::string>(const std::string& id)> shard_command;
};

/// The shard IDs, all or only those without a file yet. @throws std::invalid_argument when the
/// shard folder holds a stale or foreign file (ShardStore::ReadAll).
std::vector<std::string> ListShards(const ShardedExperiment& experiment,
                                    const ShardRunOptions& options, bool pending_only);

/// Runs shard `id` and writes its file; returns false, running nothing, when its file is there
/// already. @throws std::invalid_argument for an ID that is not a shard, or a stale file.
bool RunOneShard(const ShardedExperiment& experiment, const std::string& id,
                 const ShardRunOptions& options);

/// Builds the tables, timings.csv and manifest.json from every shard file, all together or not
/// at all, and returns their names. @throws std::invalid_argument naming the missing shards.
std::vector<std::string> MergeShards(const ShardedExperiment& experiment,
                                     const ShardRunOptions& options);

/// Runs every shard without a file (serially, or `jobs` processes at a time), then merges. A
/// shard that fails does not stop the others; the run then throws std::runtime_error naming each
/// failed shard and its error, and writes no tables.
std::vector<std::string> RunAllShards(const ShardedExperiment& experiment,
                                      const ShardRunOptions& options);

}  // namespace placegrasp
