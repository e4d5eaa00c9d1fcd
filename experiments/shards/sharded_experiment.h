#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace placegrasp {

class ProgressBar;

/// The tables an experiment merges from its shards, and the manifest's part that only the
/// experiment knows (its options, scenarios, what it skipped).
struct MergedTables {
  std::vector<std::pair<std::string, std::string>> files;  ///< file name → text
  nlohmann::json manifest = nlohmann::json::object();
};

/// An experiment as a list of shards (DESIGN §10): each shard runs on its own, in any process
/// or machine, and its result depends only on the shard, the config and the code; the tables
/// are a function of the shard results, so a serial, a parallel and a distributed run merge to
/// the same bytes. Measured times are the exception: a result keeps them under "timings", and
/// Merge writes them to timings.csv, never into a table.
class ShardedExperiment {
 public:
  virtual ~ShardedExperiment() = default;

  /// "paper_tables", "sweep", "solver_comparison" or "sensing"; part of the config hash.
  virtual std::string kind() const = 0;
  /// The config first, then every file it names whose text decides the results (scene files);
  /// the config hash covers their text.
  virtual std::vector<std::string> inputs() const = 0;
  /// The shard IDs in merge order, each a file-name-safe string.
  virtual std::vector<std::string> shards() const = 0;
  /// Runs shard `id` (one of shards()); its progress lines go through `log`.
  /// @throws std::invalid_argument (bad input) or std::runtime_error; the other shards are not
  /// affected.
  virtual nlohmann::json RunShard(const std::string& id, ProgressBar& log) const = 0;
  /// The tables from every shard's result, in shards() order.
  virtual MergedTables Merge(const std::vector<nlohmann::json>& results) const = 0;
};

/// shards() of an experiment whose shards are a list of units, each with its id().
template <typename Unit>
std::vector<std::string> UnitIds(const std::vector<Unit>& units) {
  std::vector<std::string> ids;
  for (const Unit& u : units) ids.push_back(u.id());
  return ids;
}

/// The unit of shard `id`.
/// @throws std::invalid_argument "'<id>' is not a shard of <config><why>".
template <typename Unit>
const Unit& UnitOfShard(const std::vector<Unit>& units, const std::string& id,
                        const std::string& config, const std::string& why = "") {
  for (const Unit& u : units) {
    if (u.id() == id) return u;
  }
  throw std::invalid_argument("'" + id + "' is not a shard of " + config + why);
}

}  // namespace placegrasp
