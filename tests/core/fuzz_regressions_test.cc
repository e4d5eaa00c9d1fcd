// Replays the fuzzers' seeds and every input they found a bug with (tests/fuzz/regressions/) in
// the normal build: each must parse or be refused with std::invalid_argument, never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz/fuzz_targets.h"

namespace placegrasp {
namespace {

using Target = int (*)(const std::uint8_t*, size_t);

int Replay(const std::string& name, Target target) {
  int replayed = 0;
  for (const char* kind : {"seeds", "regressions"}) {
    const std::filesystem::path folder =
        std::filesystem::path(PLACEGRASP_SOURCE_DIR) / "tests/fuzz" / kind / name;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.path().filename().string().front() == '.') continue;
      std::ifstream in(entry.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      ++replayed;
    }
  }
  return replayed;
}

TEST(FuzzRegressions, SceneInputs) { EXPECT_GT(Replay("scene", fuzz::FuzzScene), 0); }
TEST(FuzzRegressions, GraspsJsonInputs) {
  EXPECT_GT(Replay("grasps_json", fuzz::FuzzGraspsJson), 0);
}
TEST(FuzzRegressions, GraspsCsvInputs) { EXPECT_GT(Replay("grasps_csv", fuzz::FuzzGraspsCsv), 0); }
TEST(FuzzRegressions, GraspsNpyInputs) { EXPECT_GT(Replay("grasps_npy", fuzz::FuzzGraspsNpy), 0); }
TEST(FuzzRegressions, MeshInputs) { EXPECT_GT(Replay("mesh", fuzz::FuzzMesh), 0); }

}  // namespace
}  // namespace placegrasp
