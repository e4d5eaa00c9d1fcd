#include "experiments/shards/shard_store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/util/host_name.h"

namespace placegrasp {
namespace {

constexpr int kShardFormat = 1;

std::string ReadText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read " + what + " '" + path + "'");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::string ConfigHash(const std::string& kind, const std::vector<std::string>& inputs) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto mix = [&hash](const std::string& bytes) {
    for (const unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
    hash = (hash ^ 0xffu) * 1099511628211ull;  // a separator no text byte can imitate
  };
  mix(kind);
  for (const std::string& path : inputs) mix(ReadText(path, "the experiment input"));
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

ShardStore::ShardStore(std::string out_dir, std::string kind, std::string commit,
                       std::string config_hash)
    : directory_(std::move(out_dir) + "/shards"),
      kind_(std::move(kind)),
      commit_(std::move(commit)),
      config_hash_(std::move(config_hash)) {}

std::string ShardStore::PathOf(const std::string& id) const {
  return directory_ + "/" + id + ".json";
}

bool ShardStore::Done(const std::string& id) const {
  return std::filesystem::is_regular_file(PathOf(id));
}

void ShardStore::CheckFile(const std::string& path, const nlohmann::json& file) const {
  const auto text = [&file](const char* key) {
    return file.contains(key) && file[key].is_string() ? file[key].get<std::string>()
                                                       : std::string("?");
  };
  std::string why;
  if (text("experiment") != kind_) {
    why = "it belongs to a " + text("experiment") + " run, and this run is " + kind_;
  } else if (text("commit") != commit_) {
    why = "it was written by commit " + text("commit") + ", and this run is commit " + commit_;
  } else if (text("config_hash") != config_hash_) {
    why = "the config or a scene file it names has changed since it was written (config hash " +
          text("config_hash") + ", now " + config_hash_ + ")";
  } else {
    return;
  }
  throw std::invalid_argument(path + ": stale shard: " + why + "; remove " + directory_ +
                              " (or choose another --out) to start afresh, or rerun with the "
                              "commit and config that wrote it");
}

std::map<std::string, nlohmann::json> ShardStore::ReadAll(
    const std::vector<std::string>& ids) const {
  std::map<std::string, nlohmann::json> files;
  if (!std::filesystem::is_directory(directory_)) return files;
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") {
      names.push_back(entry.path().string());
    }
  }
  std::sort(names.begin(), names.end());
  for (const std::string& path : names) {
    const std::string id = std::filesystem::path(path).stem().string();
    nlohmann::json file = Read(id);  // refuses a broken or stale file
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
      throw std::invalid_argument(path +
                                  ": not a shard of this config (its shards are listed by "
                                  "--list-shards): remove it, or choose another --out");
    }
    files.emplace(id, std::move(file));
  }
  return files;
}

void ShardStore::Write(const std::string& id, const nlohmann::json& result, double seconds) const {
  const nlohmann::json file = {{"placegrasp_shard", kShardFormat},
                               {"experiment", kind_},
                               {"shard", id},
                               {"commit", commit_},
                               {"config_hash", config_hash_},
                               {"host", HostName()},
                               {"hardware_threads", std::thread::hardware_concurrency()},
                               {"seconds", seconds},
                               {"result", result}};
  std::filesystem::create_directories(directory_);
  OutputFiles output;
  output.AddText(PathOf(id), file.dump(1) + "\n");
  output.Commit();
}

nlohmann::json ShardStore::Read(const std::string& id) const {
  const std::string path = PathOf(id);
  if (!Done(id)) throw std::invalid_argument(path + ": shard " + id + " has not been run");
  nlohmann::json file;
  try {
    file = nlohmann::json::parse(ReadText(path, "the shard file"));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not a shard file (" + e.what() +
                                "): remove it and run "
                                "again");
  }
  const auto has = [&file](const char* key, bool (nlohmann::json::*is)() const noexcept) {
    return file.contains(key) && (file[key].*is)();
  };
  if (!file.is_object() || !has("placegrasp_shard", &nlohmann::json::is_number) ||
      file["placegrasp_shard"] != kShardFormat || !has("shard", &nlohmann::json::is_string) ||
      file["shard"] != id || !has("host", &nlohmann::json::is_string) ||
      !has("seconds", &nlohmann::json::is_number) || !has("result", &nlohmann::json::is_object)) {
    throw std::invalid_argument(path +
                                ": not a shard file of this version of placegrasp: "
                                "remove it and run again");
  }
  CheckFile(path, file);
  return file;
}

}  // namespace placegrasp
