#include "experiments/runners/paper_experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace placegrasp {
namespace {

std::string WriteConfig(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadPaperExperimentConfig(WriteConfig("paper_config_test.yaml", text));
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    return message.substr(message.find(':') + 1);  // without the temporary path
  }
  return "no error";
}

TEST(PaperExperimentConfig, DefaultsAndEveryKey) {
  const PaperExperimentConfig c = LoadPaperExperimentConfig(
      WriteConfig("paper_config_ok.yaml",
                  "experiment: paper_tables\ntasks: [connector-insertion]\nscenarios: 2\nseed: 3\n"
                  "grasps: 20\ntop_k: 4\nmethods: [vanilla, sodg, discrete]\nmax_seconds: 0.1\n"
                  "ablation_tasks: [mug-placing]\nablation_sets: [LxR, demo]\n"
                  "oracle: {refinement: 12, motion_step: 0.003}\nnoise: {draws: 5}\n"
                  "sweep: {d_safe: [0, 0.01], step_scales: [1], methods: [discrete]}\n"));
  EXPECT_EQ(c.tasks, std::vector<std::string>{"connector-insertion"});
  EXPECT_EQ(c.scenarios, 2);
  EXPECT_EQ(c.top_k, 4);
  EXPECT_EQ(c.ablation_sets.size(), 2u);
  EXPECT_EQ(c.oracle.refinement, 12);
  EXPECT_EQ(c.noise_draws, 5);
  EXPECT_EQ(c.sweep_d_safe, (std::vector<double>{0, 0.01}));
  const PaperExperimentConfig d =
      LoadPaperExperimentConfig(WriteConfig("paper_config_min.yaml", "experiment: paper_tables\n"));
  EXPECT_EQ(d.tasks.size(), 3u);
  EXPECT_EQ(d.methods.front(), "vanilla");
  const PaperExperimentConfig t = LoadPaperExperimentConfig(WriteConfig(
      "paper_trials_config.yaml",
      "experiment: paper_trials\ntrials:\n  grasp_seeds: 2\n  placements: 4\n"
      "  perception: [sensed]\n  object_error: {sigma_translation: 0.001}\n"
      "  target_error: {sigma_rotation: 0.03}\n  sensing: {cameras: 3, noise: 0, voxel: 0.005}\n"
      "  in_hand_noise: {tasks: [mug-placing], sigma_translation: [0, 0.001]}\n"
      "  discrete_placement_orders: [nominal-outward]\n"
      "  bootstrap: {resamples: 100, seed: 9}\n"));
  EXPECT_EQ(t.kind, "paper_trials");
  const PaperExperimentConfig g = LoadPaperExperimentConfig(
      WriteConfig("paper_grasps_config.yaml",
                  "experiment: paper_trials\ngrasps: {connector-insertion: 300}\n"));
  EXPECT_EQ(g.GraspsFor("connector-insertion", "real"), 300);
  EXPECT_EQ(g.GraspsFor("mug-hanging", "procedural"), 100);
  EXPECT_EQ(GraspCounts(g).dump(),
            R"({"connector-insertion":300,"mug-hanging":100,"mug-placing":100})");
  const PaperExperimentConfig m = LoadPaperExperimentConfig(WriteConfig(
      "paper_grasps_by_meshes_config.yaml",
      "experiment: paper_trials\ngrasps: {connector-insertion: {real: 600}, mug-hanging: 50}\n"));
  EXPECT_EQ(m.GraspsFor("connector-insertion", "procedural"), 100);
  EXPECT_EQ(m.GraspsFor("connector-insertion", "real"), 600);
  EXPECT_EQ(m.GraspsFor("mug-hanging", "real"), 50);
  EXPECT_EQ(GraspCounts(m).dump(),
            R"({"connector-insertion":{"procedural":100,"real":600},"mug-hanging":50,)"
            R"("mug-placing":100})");
  EXPECT_EQ(t.trials.grasp_seeds, 2);
  EXPECT_EQ(t.trials.placements, 4);
  EXPECT_EQ(t.trials.perception, std::vector<Perception>{Perception::kSensed});
  EXPECT_EQ(t.trials.settings.object.sigma_translation, 0.001);
  EXPECT_NEAR(t.trials.settings.object.sigma_rotation, M_PI / 180, 1e-15);  // the default
  EXPECT_EQ(t.trials.settings.target.sigma_rotation, 0.03);
  EXPECT_EQ(t.trials.settings.sense.cameras, 3);
  EXPECT_EQ(t.trials.settings.sensing.tsdf.voxel, 0.005);
  EXPECT_EQ(t.trials.noise_tasks, std::vector<std::string>{"mug-placing"});
  EXPECT_EQ(t.trials.in_hand_noise, (std::vector<double>{0, 0.001}));
  EXPECT_EQ(t.trials.discrete_placement_orders,
            std::vector<PlacementOrder>{PlacementOrder::kNominalOutward});
  EXPECT_EQ(t.trials.resamples, 100);
  EXPECT_EQ(t.trials.bootstrap_seed, 9u);
}

TEST(PaperExperimentConfig, MalformedConfigsNameLineAndKey) {
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nscenario: 2\n").substr(0, 26),
            "2: scenario: unknown key; ");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nseed: 1\nseed: 2\n"),
            "3: seed: is given twice; keep one");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\ntasks: [mug-juggling]\n"),
            "2: tasks: unknown task 'mug-juggling'; use mug-hanging, mug-placing or "
            "connector-insertion");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nscenarios: 0\n"),
            "2: scenarios: expected a whole number in [1, 1000], got 0");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nprior_breaking: 1.5\n"),
            "2: prior_breaking: is a share: use 0 to 1");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nprior_breaking: -0.1\n"),
            "2: prior_breaking: must be ≥ 0, got -0.1");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nablation_sets: [LR]\n"),
            "2: ablation_sets: unknown placing set 'LR'; use L, R, LxR, demo or ndf");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\noracle: {refinement: 0.5}\n"),
            "2: oracle: oracle refinement must be 1 or more");
  EXPECT_EQ(ErrorOf("experiment: paper_tables\nsweep: {d_safe: [-1]}\n"),
            "2: sweep.d_safe[0]: must be a non-negative length in metres, got -1");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ngrasps:\n  mug-placing: 0\n"),
            "3: grasps.mug-placing: expected a whole number in [1, 100000], got 0");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ngrasps: {mug-juggling: 5}\n").substr(0, 35),
            "2: grasps.mug-juggling: unknown key");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ngrasps:\n  mug-hanging: {sim: 5}\n").substr(0, 35),
            "3: grasps.mug-hanging.sim: unknown ");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ngrasps:\n  mug-hanging: {real: -5}\n"),
            "3: grasps.mug-hanging.real: expected a whole number in [1, 100000], got -5");
  EXPECT_EQ(ErrorOf("experiment: solver_comparison\n"),
            "1: experiment: must be paper_tables or paper_trials");
  // The protocol on trials: its block, only there, and each key checked.
  EXPECT_EQ(ErrorOf("experiment: paper_tables\ntrials: {placements: 2}\n"),
            "2: trials: belongs to `experiment: paper_trials`");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ntrials: {perception: [xray]}\n"),
            "2: trials.perception: unknown perception 'xray'; use perfect or sensed");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ntrials:\n  placements: -1\n"),
            "3: trials.placements: expected a whole number in [0, 100], got -1");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ntrials:\n  discrete_placement_orders: [random]\n"),
            "3: trials.discrete_placement_orders: unknown placement order 'random'; use grid or "
            "nominal-outward");
  EXPECT_EQ(ErrorOf("experiment: paper_trials\ntrials:\n  object_error: {sigma_rotation: -1}\n"),
            "3: trials.object_error.sigma_rotation: must be ≥ 0, got -1");
  EXPECT_EQ(
      ErrorOf("experiment: paper_trials\ntrials:\n  in_hand_noise: {sigma_translation: []}\n"),
      "3: trials.in_hand_noise.sigma_translation: expected a non-empty list");
  EXPECT_NE(ErrorOf("experiment: paper_tables\nmethods: [simplex]\n")
                .find("unknown method 'simplex'; use vanilla, sodg, discrete"),
            std::string::npos);
}

TEST(SodgRule, ThePapersSemanticRules) {
  EXPECT_FALSE(SodgFeasible("mug-hanging", "handle"));
  EXPECT_TRUE(SodgFeasible("mug-hanging", "rim"));
  EXPECT_FALSE(SodgFeasible("mug-placing", "body"));
  EXPECT_TRUE(SodgFeasible("mug-placing", "handle"));
  EXPECT_TRUE(SodgFeasible("connector-insertion", "top"));
  EXPECT_FALSE(SodgFeasible("connector-insertion", "side"));
}

}  // namespace
}  // namespace placegrasp
