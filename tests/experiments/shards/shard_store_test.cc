#include "experiments/shards/shard_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigHash, ChangesWithTheKindAndEveryInputsText) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("c.yaml")) << "a: 1\n";
  std::ofstream(dir.File("s.yaml")) << "b: 2\n";
  const std::string base = ConfigHash("paper_tables", {dir.File("c.yaml"), dir.File("s.yaml")});
  EXPECT_EQ(base.size(), 16u);
  EXPECT_EQ(base, ConfigHash("paper_tables", {dir.File("c.yaml"), dir.File("s.yaml")}));
  EXPECT_NE(base, ConfigHash("sweep", {dir.File("c.yaml"), dir.File("s.yaml")}));
  EXPECT_NE(base, ConfigHash("paper_tables", {dir.File("c.yaml")}));
  std::ofstream(dir.File("s.yaml")) << "b: 3\n";
  EXPECT_NE(base, ConfigHash("paper_tables", {dir.File("c.yaml"), dir.File("s.yaml")}));
  EXPECT_NE(ErrorOf([&] {
              ConfigHash("sweep", {dir.File("none.yaml")});
            }).find("cannot read the experiment input"),
            std::string::npos);
}

TEST(ShardStore, WritesReadsAndRefusesWhatAnotherRunWrote) {
  test::TemporaryDirectory dir;
  const ShardStore store(dir.File("out"), "paper_tables", "abc", "0123");
  EXPECT_FALSE(store.Done("a.0"));
  EXPECT_TRUE(store.ReadAll({"a.0"}).empty());  // no folder yet
  store.Write("a.0", {{"rows", "x,1\n"}}, 1.5);
  ASSERT_TRUE(store.Done("a.0"));
  const nlohmann::json file = store.Read("a.0");
  EXPECT_EQ(file["result"]["rows"], "x,1\n");
  EXPECT_EQ(file["seconds"], 1.5);
  EXPECT_EQ(file["commit"], "abc");
  EXPECT_EQ(store.ReadAll({"a.0", "a.1"}).size(), 1u);

  const auto refusal = [&](const ShardStore& other) {
    return ErrorOf([&] { other.ReadAll({"a.0"}); });
  };
  EXPECT_NE(refusal(ShardStore(dir.File("out"), "paper_tables", "def", "0123"))
                .find("stale shard: it was written by commit abc, and this run is commit def"),
            std::string::npos);
  EXPECT_NE(refusal(ShardStore(dir.File("out"), "paper_tables", "abc", "4567"))
                .find("has changed since it was written (config hash 0123, now 4567)"),
            std::string::npos);
  EXPECT_NE(refusal(ShardStore(dir.File("out"), "sweep", "abc", "0123"))
                .find("it belongs to a paper_tables run, and this run is sweep"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { store.ReadAll({"b.0"}); }).find("a.0.json: not a shard of this config"),
            std::string::npos);

  std::ofstream(dir.File("out/shards/a.1.json")) << "{\"rows\":";
  EXPECT_NE(ErrorOf([&] {
              store.ReadAll({"a.0", "a.1"});
            }).find("a.1.json: not a shard file"),
            std::string::npos);
  std::ofstream(dir.File("out/shards/a.1.json")) << "{\"shard\": \"a.1\"}";
  EXPECT_NE(ErrorOf([&] { store.Read("a.1"); }).find("not a shard file of this version"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { store.Read("a.2"); }).find("shard a.2 has not been run"),
            std::string::npos);
  // Only complete files: Write leaves no temporary beside them.
  for (const auto& entry : std::filesystem::directory_iterator(dir.File("out/shards"))) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace placegrasp
