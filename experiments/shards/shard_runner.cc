#include "experiments/shards/shard_runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/shards/process_pool.h"
#include "experiments/shards/shard_store.h"

namespace placegrasp {
namespace {

ShardStore StoreOf(const ShardedExperiment& experiment, const ShardRunOptions& options) {
  return ShardStore(options.out_dir, experiment.kind(), options.commit,
                    ConfigHash(experiment.kind(), experiment.inputs()));
}

// The log's last non-empty line: what a failed shard process said last.
std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

// The shard IDs, refused when two are the same (two shards would write one file).
std::vector<std::string> UniqueShards(const ShardedExperiment& experiment) {
  std::vector<std::string> ids = experiment.shards();
  std::vector<std::string> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  const auto twin = std::adjacent_find(sorted.begin(), sorted.end());
  if (twin != sorted.end()) {
    throw std::invalid_argument(experiment.inputs().front() + ": two shards share the ID '" +
                                *twin + "': list each task, scene and setting once");
  }
  return ids;
}

// Runs shard `id` and writes its file with the shard's wall time.
void RunAndWrite(const ShardedExperiment& experiment, const ShardStore& store,
                 const std::string& id, ProgressBar& log) {
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json result = experiment.RunShard(id, log);
  store.Write(id, result, SecondsSince(start));
}

// The IDs of `ids` that have no file among `files`.
std::vector<std::string> Missing(const std::vector<std::string>& ids,
                                 const std::map<std::string, nlohmann::json>& files) {
  std::vector<std::string> missing;
  for (const std::string& id : ids) {
    if (!files.count(id)) missing.push_back(id);
  }
  return missing;
}

// The tables from every shard file of `ids` in `store`.
std::vector<std::string> Merge(const ShardedExperiment& experiment, const ShardStore& store,
                               const std::vector<std::string>& ids,
                               const ShardRunOptions& options) {
  std::map<std::string, nlohmann::json> files = store.ReadAll(ids);
  const std::vector<std::string> missing = Missing(ids, files);
  if (!missing.empty()) {
    throw std::invalid_argument("--merge: " + std::to_string(missing.size()) + " of " +
                                std::to_string(ids.size()) + " shards have no file in " +
                                store.directory() + " (the first: " + missing.front() +
                                "): run them first (without --merge, or with --shard ID)");
  }
  std::vector<nlohmann::json> results;
  std::set<std::string> hosts;
  double shard_seconds = 0;
  for (const std::string& id : ids) {
    nlohmann::json& file = files.at(id);
    hosts.insert(file["host"].get<std::string>());
    shard_seconds += file["seconds"].get<double>();
    results.push_back(std::move(file["result"]));
  }
  MergedTables merged;
  try {
    merged = experiment.Merge(results);
  } catch (const nlohmann::json::exception& e) {  // a result edited by hand
    throw std::invalid_argument(store.directory() +
                                ": a shard's result is not what this version "
                                "of placegrasp writes (" +
                                e.what() + "): remove the folder and run again");
  }
  std::filesystem::create_directories(options.out_dir);
  std::vector<std::string> names;
  OutputFiles outputs;
  for (const auto& [name, text] : merged.files) {
    names.push_back(name);
    outputs.AddText(options.out_dir + "/" + name, text);
  }
  nlohmann::json manifest = {{"experiment", experiment.kind()},
                             {"config", experiment.inputs().front()},
                             {"inputs", experiment.inputs()},
                             {"commit", options.commit},
                             {"config_hash", store.config_hash()},
                             {"date", UtcNow()},
                             {"shards", ids.size()},
                             {"hosts", hosts},
                             {"shard_seconds", shard_seconds},
                             {"outputs", names}};
  manifest.update(merged.manifest);
  outputs.AddText(options.out_dir + "/manifest.json", manifest.dump(1) + "\n");
  outputs.Commit();
  names.push_back("manifest.json");
  return names;
}

}  // namespace

std::vector<std::string> ListShards(const ShardedExperiment& experiment,
                                    const ShardRunOptions& options, bool pending_only) {
  const std::vector<std::string> ids = UniqueShards(experiment);
  const std::map<std::string, nlohmann::json> files = StoreOf(experiment, options).ReadAll(ids);
  return pending_only ? Missing(ids, files) : ids;
}

bool RunOneShard(const ShardedExperiment& experiment, const std::string& id,
                 const ShardRunOptions& options) {
  const std::vector<std::string> ids = UniqueShards(experiment);
  if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
    throw std::invalid_argument("--shard: '" + id + "' is not a shard of " +
                                experiment.inputs().front() + " (--list-shards lists them)");
  }
  const ShardStore store = StoreOf(experiment, options);
  if (store.Done(id)) {
    (void)store.Read(id);  // refuses a stale file
    return false;
  }
  ProgressBar log(id, 0, false);
  RunAndWrite(experiment, store, id, log);
  return true;
}

std::vector<std::string> MergeShards(const ShardedExperiment& experiment,
                                     const ShardRunOptions& options) {
  return Merge(experiment, StoreOf(experiment, options), UniqueShards(experiment), options);
}

std::vector<std::string> RunAllShards(const ShardedExperiment& experiment,
                                      const ShardRunOptions& options) {
  const std::vector<std::string> all = UniqueShards(experiment);
  const ShardStore store = StoreOf(experiment, options);
  const std::vector<std::string> pending = Missing(all, store.ReadAll(all));
  ProgressBar bar(experiment.kind() + " (shards)", static_cast<long>(all.size()), options.progress);
  if (pending.size() < all.size()) {
    bar.Print("%zu of %zu shards are done already (%s/shards): skipping them\n",
              all.size() - pending.size(), all.size(), options.out_dir.c_str());
    bar.Advance(static_cast<long>(all.size() - pending.size()));
  }
  std::vector<std::string> failures;
  if (options.jobs <= 1) {
    for (const std::string& id : pending) {
      try {
        RunAndWrite(experiment, store, id, bar);
      } catch (const std::exception& e) {
        failures.push_back(id + ": " + e.what());
        bar.Print("shard %s failed: %s\n", id.c_str(), e.what());
      }
      bar.Advance();
    }
  } else {
    const std::string logs = options.out_dir + "/logs";
    std::filesystem::create_directories(logs);
    std::vector<ProcessJob> jobs;
    for (const std::string& id : pending) {
      jobs.push_back({id, options.shard_command(id), logs + "/" + id + ".log"});
    }
    RunProcesses(jobs, options.jobs, [&](const ProcessOutcome& outcome) {
      if (outcome.failure.empty()) {
        bar.Print("shard %s done\n", outcome.name.c_str());
      } else {
        const std::string log = logs + "/" + outcome.name + ".log";
        failures.push_back(outcome.name + ": " + outcome.failure + " (its log " + log +
                           " ends: " + LastLine(log) + ")");
        bar.Print("shard %s failed: %s\n", outcome.name.c_str(), failures.back().c_str());
      }
      bar.Advance();
    });
  }
  if (!failures.empty()) {
    std::string text = std::to_string(failures.size()) + " of " + std::to_string(pending.size()) +
                       " shards failed, so no tables were written; the other shards' files are "
                       "kept, and a rerun after fixing the cause runs only the failed ones:";
    for (const std::string& f : failures) text += "\n  " + f;
    throw std::runtime_error(text);
  }
  return Merge(experiment, store, all, options);
}

}  // namespace placegrasp
