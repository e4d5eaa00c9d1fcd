#include "experiments/runners/sensing_experiment.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiments/runners/experiment_runner.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

const char* const kConfig =
    "experiment: sensing\ntasks: [mug-hanging]\nnoise_levels: [0]\nvoxels: [0.008]\n"
    "cameras: [2]\nmethods: [tsdf]\nmodes: [conservative, nominal]\ngrasps: 12\n";

std::string ErrorOf(const test::TemporaryDirectory& dir, const std::string& text) {
  std::ofstream(dir.File("c.yaml")) << text;
  try {
    LoadSensingExperimentConfig(dir.File("c.yaml"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(SensingExperimentConfig, RefusesBadConfigsNamingTheKey) {
  test::TemporaryDirectory dir;
  const std::string base = kConfig;
  const std::pair<std::string, std::string> cases[] = {
      {base + "colour: red\n", "colour"},
      {"experiment: sensing\ntasks: [mug-hanging]\n",
       "noise_levels: missing; this key is required"},
      {"experiment: sensing\ntasks: [a]\nnoise_levels: [-1]\nvoxels: [0.01]\ncameras: [2]\n"
       "methods: [tsdf]\n",
       "noise_levels[0]: must be ≥ 0, got -1"},
      {"experiment: sensing\ntasks: [a]\nnoise_levels: [0]\nvoxels: [0.01]\ncameras: [2]\n"
       "methods: [voxblox]\n",
       "unknown method 'voxblox'"},
      {"experiment: sensing\ntasks: [a]\nnoise_levels: [0]\nvoxels: [0.01]\ncameras: [2]\n"
       "methods: [tsdf]\nmodes: [exact]\n",
       "modes: unknown clearance mode 'exact'"},
  };
  for (const auto& [text, sentence] : cases) {
    const std::string message = ErrorOf(dir, text);
    EXPECT_NE(message.find(sentence), std::string::npos) << message;
    EXPECT_NE(message.find(dir.File("c.yaml")), std::string::npos) << message;
  }
}

// One small run: every row's decisions add up, and the files appear together.
TEST(SensingExperiment, WritesOneConsistentRowPerRun) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("c.yaml")) << kConfig;
  RunExperiment(dir.File("c.yaml"), dir.File("out"), "test", false);
  std::ifstream csv(dir.File("out/sensing.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("task,cameras,noise,method,voxel,mode,grasps,feasible_true,", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 12u) << line;
    const int grasps = std::stoi(cells[6]), truth = std::stoi(cells[7]),
              sensed = std::stoi(cells[8]), false_feasible = std::stoi(cells[10]),
              missed = std::stoi(cells[11]);
    EXPECT_EQ(sensed - truth, false_feasible - missed) << line;
    // The CSV holds 6 significant digits.
    EXPECT_NEAR(std::stod(cells[9]), 1.0 - double(false_feasible + missed) / grasps, 1e-6) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2);  // one per mode
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/manifest.json")));
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/timings.csv")));
}

// A paper task's real-mesh scenario, its meshes from `data:`.
TEST(SensingExperiment, RunsARealMeshScenario) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("c.yaml"))
      << "experiment: sensing\ntasks: [\"real:connector-insertion\"]\nnoise_levels: [0]\n"
      << "voxels: [0.008]\ncameras: [2]\nmethods: [tsdf]\ngrasps: 12\ndata: " << data << "\n";
  RunExperiment(dir.File("c.yaml"), dir.File("out"), "test", false);
  std::ifstream csv(dir.File("out/sensing.csv"));
  std::string header, line;
  std::getline(csv, header);
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line.rfind("real:connector-insertion,2,", 0), 0u) << line;
  EXPECT_FALSE(std::getline(csv, line)) << "one row expected";
}

}  // namespace
}  // namespace placegrasp
