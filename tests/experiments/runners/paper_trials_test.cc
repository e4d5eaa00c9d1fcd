#include "experiments/runners/paper_trials.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "experiments/runners/experiment_runner.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

// Two scenarios of one grasp seed, two methods and the discrete search at twice the steps,
// perfect and sensed perception, the in-hand noise at two σ and the ablation on two sets: every
// path of a shard, small.
const char* const kConfig =
    "experiment: paper_trials\ntasks: [mug-hanging]\nmeshes: [procedural]\nscenarios: 2\n"
    "prior_breaking: 0\n"
    "grasps: 16\ntop_k: 3\nmethods: [vanilla, discrete]\nablation_tasks: [mug-hanging]\n"
    "ablation_sets: [LxR, ndf]\n"
    "trials:\n  grasp_seeds: 1\n  placements: 2\n  perception: [perfect, sensed]\n"
    "  sensing: {voxel: 0.008}\n"
    "  in_hand_noise: {tasks: [mug-hanging], sigma_translation: [0, 0.002]}\n"
    "  discrete_step_scales: [2]\n"
    "  bootstrap: {resamples: 200}\n";

using Table = std::vector<std::map<std::string, std::string>>;

// The fields of one CSV line, a field in double quotes possibly holding commas.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"', ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

Table ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Fields(line);
  Table rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Fields(line);
    EXPECT_EQ(cells.size(), header.size()) << path << ": " << line;
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < header.size() && k < cells.size(); ++k) {
      EXPECT_FALSE(row.count(header[k])) << path << ": column " << header[k] << " twice";
      row[header[k]] = cells[k];
    }
    rows.push_back(row);
  }
  return rows;
}

// The tables agree with the trials they count: each method's executed grasps and successes in
// success.csv are its rows in trials.csv; recall's totals are the achievable candidates of
// per_grasp.csv; an achievable candidate had a successful truth trial.
TEST(PaperTrials, TheProtocolOnATinyConfigEndToEnd) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("c.yaml")) << kConfig;
  RunExperiment(dir.File("c.yaml"), dir.File("out"), "test", false);
  const Table trials = ReadCsv(dir.File("out/trials.csv"));
  std::map<std::string, std::pair<int, int>> executed;  // perception/method → (trials, successes)
  for (const auto& t : trials) {
    auto& [count, successes] = executed[t.at("perception") + "/" + t.at("method")];
    ++count, successes += std::stoi(t.at("success"));
    if (t.at("success") == "1") {
      EXPECT_EQ(t.at("stage"), "done");
    }
  }
  const Table success = ReadCsv(dir.File("out/success.csv"));
  ASSERT_EQ(success.size(), 6u);  // 2 perceptions × 3 method rows
  EXPECT_EQ(success[2].at("method"), "discrete step_x2");
  for (const auto& row : success) {
    const auto& [count, successes] = executed.at(row.at("perception") + "/" + row.at("method"));
    EXPECT_EQ(std::stoi(row.at("executed")), count);
    EXPECT_EQ(std::stoi(row.at("successes")), successes);
    EXPECT_LE(count, 2 * 3);  // top_k per scenario
    EXPECT_LE(std::stod(row.at("ci_low")), std::stod(row.at("success_rate")));
    EXPECT_GE(std::stod(row.at("ci_high")), std::stod(row.at("success_rate")));
    EXPECT_FALSE(row.at("paper").empty());
    if (row.at("method").rfind("discrete", 0) == 0) {  // a search takes time
      EXPECT_GT(std::stod(row.at("seconds_per_grasp")), 0) << row.at("method");
    }
  }
  long achievable = 0;
  for (const auto& g : ReadCsv(dir.File("out/per_grasp.csv"))) {
    achievable += std::stoi(g.at("achievable"));
    if (g.at("achievable") == "1") {
      EXPECT_GE(std::stoi(g.at("truth_trials")), 1);
    }
    if (g.at("pick_ok") == "0") {
      EXPECT_EQ(g.at("truth_trials"), "0");
    }
  }
  for (const auto& row : ReadCsv(dir.File("out/recall.csv"))) {
    EXPECT_EQ(std::stol(row.at("achievable")), achievable) << row.at("method");
  }
  const Table noise = ReadCsv(dir.File("out/in_hand_noise.csv"));
  ASSERT_EQ(noise.size(), 6u);  // 2 σ × 3 method rows
  EXPECT_EQ(noise[0].at("sigma_translation"), "0");
  EXPECT_EQ(noise[3].at("sigma_translation"), "0.002");
  const Table ablation = ReadCsv(dir.File("out/ablation.csv"));
  ASSERT_EQ(ablation.size(), 4u);  // 2 perceptions × 2 sets
  EXPECT_EQ(ablation[1].at("placing_set"), "ndf");
  EXPECT_EQ(ReadCsv(dir.File("out/quality.csv")).size(), 5u);
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/manifest.json")));
}

// Without truth trials (placements: 0) nothing is achievable and recall is empty; the
// nominal-outward row executes the very grasps of the grid-order row, since the order decides
// only which clear placement is the witness.
TEST(PaperTrials, ANominalOutwardRowExecutesTheSameGraspsAndTruthCanBeSkipped) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("c.yaml"))
      << "experiment: paper_trials\ntasks: [mug-hanging]\nmeshes: [procedural]\nscenarios: 1\n"
         "prior_breaking: 0\ngrasps: 16\ntop_k: 3\nmethods: [discrete]\nablation_tasks: []\n"
         "trials:\n  grasp_seeds: 1\n  placements: 0\n  perception: [perfect]\n"
         "  in_hand_noise: {tasks: []}\n  discrete_placement_orders: [nominal-outward]\n"
         "  bootstrap: {resamples: 50}\n";
  RunExperiment(dir.File("c.yaml"), dir.File("out"), "test", false);
  std::map<std::string, std::set<std::string>> executed;  // method → grasp ids
  for (const auto& t : ReadCsv(dir.File("out/trials.csv"))) {
    executed[t.at("method")].insert(t.at("grasp"));
    EXPECT_EQ(t.at("achievable"), "0");
  }
  ASSERT_EQ(executed.size(), 2u);
  EXPECT_FALSE(executed.at("discrete").empty());
  EXPECT_EQ(executed.at("discrete"), executed.at("discrete nominal-outward"));
  for (const auto& g : ReadCsv(dir.File("out/per_grasp.csv"))) {
    EXPECT_EQ(g.at("truth_trials"), "0");
    EXPECT_EQ(g.at("clear_placements"), "0");
  }
  for (const auto& row : ReadCsv(dir.File("out/recall.csv"))) {
    EXPECT_EQ(row.at("achievable"), "0");
    EXPECT_EQ(row.at("recall_all"), "");
  }
  std::ifstream manifest(dir.File("out/manifest.json"));
  const std::string text((std::istreambuf_iterator<char>(manifest)), {});
  EXPECT_NE(text.find("no truth trials (trials.placements: 0)"), std::string::npos);
}

}  // namespace
}  // namespace placegrasp
