// Physics trials' speed on the default task (README "Physics trials"): the model build, then
// trials of the first feasible grasps one after another on one thread, as trials per second; the
// reference measured in the same run is the discrete filter over the task's 200 candidates.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/wall_clock.h"
#include "experiments/fixtures/default_tasks.h"
#include "sim/physics_model.h"
#include "sim/trial.h"
#include "solvers/filter_request.h"

namespace placegrasp {
namespace {

using Clock = std::chrono::steady_clock;

int Run(int trials, const std::string& out, const std::string& commit) {
  const Scene scene = MugHangingTask();
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  auto start = Clock::now();
  const FilterRun run = RunFilter(scene, grasps, FilterRequest{});
  const double filter_s = SecondsSince(start);

  const PhysicsSettings settings;
  start = Clock::now();
  const PhysicsModel model(scene, settings);
  const double build_s = SecondsSince(start);

  int done = 0, successes = 0;
  double sim_s = 0;
  start = Clock::now();
  PhysicsState state(model);
  for (size_t i = 0; i < run.grasps.size() && done < trials; ++i) {
    const GraspDecision& d = run.filter.decisions[i];
    if (!d.feasible()) continue;
    const TrialOutcome o = RunTrial(scene, state, run.grasps[i], d.witness()->X_WOf);
    ++done, successes += o.success, sim_s += o.sim_time;
  }
  const double trials_s = SecondsSince(start);
  const nlohmann::json j = {{"commit", commit},
                            {"scene", "mug-hanging (built in)"},
                            {"filter_s", filter_s},
                            {"model_build_s", build_s},
                            {"object_boxes", model.object_pieces().size()},
                            {"trials", done},
                            {"successes", successes},
                            {"s_per_trial", trials_s / done},
                            {"trials_per_s", done / trials_s},
                            {"simulated_s_per_trial", sim_s / done},
                            {"real_time_factor", sim_s / trials_s},
                            {"trial_over_filter", trials_s / done / filter_s},
                            {"physics", settings.ToJson()}};
  std::printf("default task: filter %.3f s; physics model %.3f s (%zu object boxes)\n", filter_s,
              build_s, model.object_pieces().size());
  std::printf(
      "%d trials: %.3f s each (%.2f trials/s, %.1f x real time, %.1f filter runs), %d "
      "succeeded\n",
      done, trials_s / done, done / trials_s, sim_s / trials_s, trials_s / done / filter_s,
      successes);
  OutputFiles outputs;
  outputs.AddText(out, j.dump(1) + "\n");
  outputs.Commit();
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace
}  // namespace placegrasp

int main(int argc, char** argv) {
  int trials = 10;
  std::string out = "notebooks_data/bench/trials.json", commit = "unknown";
  CLI::App app{"placegrasp_trial_bench: physics trials per second on the default task"};
  app.add_option("--trials", trials, "trials of the first feasible grasps")->capture_default_str();
  app.add_option("--out", out, "JSON to write")->capture_default_str();
  app.add_option("--commit", commit, "commit to record")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return placegrasp::Run(trials, out, commit);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "placegrasp_trial_bench: error: %s\n", e.what());
    return 2;
  }
}
