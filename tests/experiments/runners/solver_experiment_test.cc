#include "experiments/runners/solver_experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiments/runners/experiment_runner.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

std::string Write(const test::TemporaryDirectory& dir, const std::string& name,
                  const std::string& text) {
  std::ofstream(dir.File(name)) << text;
  return dir.File(name);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(SolverExperiment, TheCommittedConfigLoads) {
  const SolverExperimentConfig config = LoadSolverExperimentConfig(
      std::string(PLACEGRASP_SOURCE_DIR) + "/experiments/configs/solver_comparison.yaml");
  EXPECT_EQ(config.scenes.size(), 2u);
  EXPECT_EQ(config.methods.size(), 10u);
  EXPECT_EQ(config.reference_refinement, 10);
}

TEST(SolverExperiment, MalformedConfigsNameFileLineAndKey) {
  test::TemporaryDirectory dir;
  const std::string good =
      "experiment: solver_comparison\nscenes:\n  - task: mug-hanging\n"
      "methods: [discrete]\n";
  const std::pair<std::string, std::string> cases[] = {
      {good + "colour: red\n", ":5: colour: unknown key"},
      {"experiment: benchmark\nscenes:\n  - task: mug-hanging\nmethods: [discrete]\n",
       ":1: experiment: must be solver_comparison"},
      {"experiment: solver_comparison\nscenes:\n  - task: shelf\nmethods: [discrete]\n",
       ":3: scenes[0].task: unknown built-in task 'shelf'"},
      {"experiment: solver_comparison\nscenes:\n  - task: mug-hanging\nmethods: [simplex]\n",
       ":4: methods: method 'simplex' is unknown"},
      {"experiment: solver_comparison\nscenes: []\nmethods: [discrete]\n",
       ":2: scenes: expected a non-empty list"},
      {good + "tolerances: [0.001, -1]\n", ":5: tolerances[1]: must be positive, got -1"},
      {good + "max_seconds: fast\n", ":5: max_seconds: expected a number, got 'fast'"},
      {"experiment: solver_comparison\nscenes:\n  - task: [mug-hanging]\nmethods: [discrete]\n",
       ":3: scenes[0].task: expected a non-empty string"},
      {"experiment: [unclosed\n", ":2: not valid YAML"},
  };
  for (const auto& [text, message] : cases) {
    const std::string path = Write(dir, "bad.yaml", text);
    try {
      LoadSolverExperimentConfig(path);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(path + message), std::string::npos)
          << e.what() << "\nexpected " << message;
    }
  }
  EXPECT_THROW(LoadSolverExperimentConfig(dir.File("missing.yaml")), std::invalid_argument);
}

TEST(SolverExperiment, WritesSummaryPerGraspAndManifest) {
  test::TemporaryDirectory dir;
  const std::string config_path =
      Write(dir, "e.yaml",
            "experiment: solver_comparison\nscenes:\n  - task: mug-hanging\n"
            "methods: [discrete, nlopt-slsqp]\ndiscrete_step_scales: [2, 1]\n"
            "tolerances: [1.0e-4]\n");
  const std::string out = dir.File("out");
  RunExperiment(config_path, out, "abc1234", false);
  const std::string summary = ReadFile(out + "/summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 3);  // 2 steps + 1 tolerance
  EXPECT_NE(summary.find("mug-hanging,step_x2,discrete,1,200,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("mug-hanging,tol_0.0001,nlopt-slsqp,1,200,"), std::string::npos);
  const std::string per_grasp = ReadFile(out + "/per_grasp.csv");
  EXPECT_EQ(std::count(per_grasp.begin(), per_grasp.end(), '\n'), 1 + 3 * 200);
  const auto manifest = nlohmann::json::parse(ReadFile(out + "/manifest.json"));
  EXPECT_EQ(manifest["commit"], "abc1234");
  EXPECT_EQ(manifest["scenes"][0]["grasp_seed"], 7);
  EXPECT_EQ(manifest["scenes"][0]["reference_placements"], 9801);
}

}  // namespace
}  // namespace placegrasp
