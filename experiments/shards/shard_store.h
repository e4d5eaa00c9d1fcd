#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace placegrasp {

/// FNV-1a (64 bit) of the experiment kind and the text of every input file, in hex: what makes
/// a shard file stale when a config or a scene it names is edited. Meshes are not hashed.
/// @throws std::invalid_argument naming a file that cannot be read.
std::string ConfigHash(const std::string& kind, const std::vector<std::string>& inputs);

/// The shard files of one run: DIR/shards/ID.json, each written atomically with the kind, the
/// commit and the config hash of the run that wrote it, the host, its hardware threads and the
/// shard's wall time.
/// Every file in DIR/shards must belong to this run: ReadAll() refuses a stale or foreign one
/// with a sentence naming it, what wrote it and what to do.
class ShardStore {
 public:
  ShardStore(std::string out_dir, std::string kind, std::string commit, std::string config_hash);

  const std::string& directory() const { return directory_; }
  const std::string& config_hash() const { return config_hash_; }
  std::string PathOf(const std::string& id) const;

  /// Whether shard `id` has its file.
  bool Done(const std::string& id) const;
  /// Every shard file in the folder, by ID, each read as Read() does. Refuses a file written by
  /// another commit, config or experiment, or not a shard of `ids` at all.
  /// @throws std::invalid_argument.
  std::map<std::string, nlohmann::json> ReadAll(const std::vector<std::string>& ids) const;
  /// Writes shard `id`'s file atomically (creating the folder).
  void Write(const std::string& id, const nlohmann::json& result, double seconds) const;
  /// The whole file of shard `id` (its "result", "seconds", "host", ...), checked for its
  /// format, kind, commit and config hash. @throws std::invalid_argument when it is missing,
  /// unreadable or stale.
  nlohmann::json Read(const std::string& id) const;

 private:
  void CheckFile(const std::string& path, const nlohmann::json& file) const;

  std::string directory_, kind_, commit_, config_hash_;
};

}  // namespace placegrasp
