#include "experiments/runners/paper_experiment.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/filter/filter_run.h"
#include "core/io/atomic_file.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/enum_names.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/evaluation/paper_metrics.h"
#include "solvers/filter_request.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

using Clock = std::chrono::steady_clock;

// One scenario with its candidates and their ground truth.
struct ScenarioTruth {
  TaskScenario scenario;
  std::vector<Grasp> grasps;
  std::vector<PickTruth> pick;
  std::vector<PlaceTruth> place;
  std::vector<char> successful;
  std::unique_ptr<ClearanceOracle> oracle;
  size_t true_placements = 0;
  double seconds = 0;
};

// The task × meshes combinations the config asks for; the real ones only when their files are
// there (else `skipped` says which file is missing, and a line says so).
std::vector<std::pair<std::string, std::string>> Variants(const PaperExperimentConfig& c,
                                                          nlohmann::json* skipped) {
  std::vector<std::pair<std::string, std::string>> variants;
  for (const std::string& meshes : c.meshes) {
    if (meshes == "real") {
      for (const std::string& file : {c.real.hanging_scene, c.real.data_dir + "/meshes"}) {
        if (!std::filesystem::exists(file)) {
          (*skipped)["real"] = "'" + file + "' does not exist";
          std::printf("skipping the real-mesh variants: '%s' does not exist\n", file.c_str());
        }
      }
      if (skipped->contains("real")) continue;
    }
    for (const std::string& task : c.tasks) variants.emplace_back(task, meshes);
  }
  return variants;
}

ScenarioTruth GroundTruth(const std::string& task, const std::string& meshes, int index,
                          const PaperExperimentConfig& c) {
  const auto start = Clock::now();
  ScenarioTruth t;
  t.scenario =
      MakeTaskScenario(task, index, c.seed, c.grasps, meshes == "real" ? &c.real : nullptr);
  t.grasps = CandidateGrasps(t.scenario.scene);
  t.oracle = std::make_unique<ClearanceOracle>(t.scenario, c.oracle);
  const ClearanceOracle& oracle = *t.oracle;
  t.true_placements = oracle.placements().size();
  t.pick.resize(t.grasps.size());
  t.place.resize(t.grasps.size());
  t.successful.assign(t.grasps.size(), 0);
  tbb::parallel_for(size_t{0}, t.grasps.size(), [&](size_t i) {
    t.pick[i] = oracle.Pick(t.grasps[i]);
    t.place[i] = oracle.Place(t.grasps[i]);
    t.successful[i] = t.pick[i].ok && t.place[i].achievable;
  });
  t.seconds = SecondsSince(start);
  return t;
}

struct MethodRun {
  std::vector<char> feasible;
  double seconds = 0;
  std::string skipped;  ///< why the method did not run, or empty
};

// The method's feasibility of every candidate of `scene` (whose placing set may be any kind).
// `prepared` is the scene's PrepareFilter over the candidates, shared by the methods (its grid
// build is not in their times).
MethodRun RunMethod(const std::string& method, const std::string& task, const Scene& scene,
                    const FilterRun& prepared, double max_seconds) {
  const std::vector<Grasp>& grasps = prepared.grasps;
  MethodRun run;
  const auto start = Clock::now();
  run.feasible.assign(grasps.size(), 0);
  if (const auto baseline = FindValue(kBaselineNames, method)) {
    for (size_t i = 0; i < grasps.size(); ++i) {
      run.feasible[i] = *baseline == Baseline::kVanilla || SodgFeasible(task, grasps[i].part);
    }
    run.seconds = SecondsSince(start);
    return run;
  }
  run.skipped = UnavailableReason(method);
  if (!run.skipped.empty()) return run;
  if (KindOf(method) == MethodKind::kContinuous && !scene.placing_set.parametrised()) {
    run.skipped = "a continuous solver needs a parametrised placing set";
    return run;
  }
  MethodSettings settings;
  settings.solver.max_seconds = max_seconds;
  const auto search = MakePlacementSearch(method, scene, prepared, settings);
  const FilterResult result =
      FilterGrasps(grasps, scene.object.X_WO0, *prepared.checker, *search, prepared.motions.get());
  for (size_t i = 0; i < grasps.size(); ++i) run.feasible[i] = result.decisions[i].feasible();
  run.seconds = SecondsSince(start);
  return run;
}

std::string Rate(long hits, long total) {
  if (total == 0) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", static_cast<double>(hits) / total);
  return text;
}

nlohmann::json ScenarioManifest(const ScenarioTruth& t) {
  long picks = 0, achievable = 0;
  for (size_t i = 0; i < t.grasps.size(); ++i) {
    picks += t.pick[i].ok;
    achievable += t.place[i].achievable;
  }
  return {{"task", t.scenario.task},
          {"index", t.scenario.index},
          {"object_mesh", t.scenario.scene.object.mesh_path.empty()
                              ? "procedural"
                              : t.scenario.scene.object.mesh_path},
          {"description", t.scenario.description},
          {"grasp_seed", t.scenario.scene.grasps.seed},
          {"grasps", t.grasps.size()},
          {"environment_parts", t.scenario.scene.environment.size()},
          {"true_placements", t.true_placements},
          {"pick_ok", picks},
          {"achievable", achievable},
          {"successful", std::count(t.successful.begin(), t.successful.end(), 1)},
          {"oracle_s", t.seconds}};
}

nlohmann::json CommonManifest(const PaperExperimentConfig& c, const std::string& kind,
                              const std::string& commit) {
  return {{"experiment", kind},
          {"config", c.path},
          {"commit", commit},
          {"date", UtcNow()},
          {"machine", {{"hardware_threads", std::thread::hardware_concurrency()}}},
          {"seed", c.seed},
          {"scenarios_per_task", c.scenarios},
          {"meshes", c.meshes},
          {"real_meshes", {{"data", c.real.data_dir}, {"hanging_scene", c.real.hanging_scene}}},
          {"grasps_per_scenario", c.grasps},
          {"grasp_detector", "antipodal (seeded per scenario)"},
          {"oracle",
           {{"refinement", c.oracle.refinement},
            {"motion_step", c.oracle.motion_step},
            {"pregrasp_distance", c.oracle.pregrasp_distance},
            {"friction", c.oracle.friction},
            {"collision", "FCL GST_INDEP on exact meshes and primitives"}}},
          {"notes",
           {"sodg is a rule-based stand-in for SODG (the paper's semantic rules), not the "
            "learned model",
            "demo is a stand-in for R-NDF predictions: demonstrated poses drawn in LxR with "
            "Gaussian noise, not a learned model",
            "scenes are procedural; the real robot, cameras and GG-CNN of the paper are "
            "replaced by simulation and the antipodal sampler"}}};
}

}  // namespace

bool SodgFeasible(const std::string& task, const std::string& part) {
  if (task == "mug-hanging") return part != "handle";
  if (task == "mug-placing") return part != "body";
  return part == "top";
}

void RunPaperExperiment(const PaperExperimentConfig& c, const std::string& out_dir,
                        const std::string& commit, bool progress) {
  const auto start = Clock::now();
  std::string per_grasp =
      "task,meshes,scenario,grasp,quality,part,pick_ok,pick_reason,achievable,successful";
  for (const std::string& m : c.methods) per_grasp += "," + m;
  per_grasp += "\n";
  std::string success =
      "task,meshes,method,executed,successes,success_rate,noise_draws,noise_successes,"
      "noise_success_rate,seconds\n";
  std::string recall =
      "task,meshes,method,vanilla_successful,recall_vanilla_hits,recall_vanilla,all_successful,"
      "recall_all_hits,recall_all\n";
  std::string ablation =
      "task,meshes,placing_set,executed,successes,success_rate,recall_all_hits,"
      "all_successful,recall_all\n";
  nlohmann::json scenarios = nlohmann::json::array(), skipped = nlohmann::json::object();
  nlohmann::json skipped_variants = nlohmann::json::object();
  const auto variants = Variants(c, &skipped_variants);
  ProgressBar bar("paper tables", static_cast<long>(variants.size()) * c.scenarios, progress);
  for (const auto& [task, meshes] : variants) {
    std::vector<MethodScore> scores(c.methods.size());
    std::vector<long> noise_draws(c.methods.size(), 0), noise_hits(c.methods.size(), 0);
    std::vector<double> seconds(c.methods.size(), 0);
    std::vector<MethodScore> ablation_scores(c.ablation_sets.size());
    const bool ablate =
        std::find(c.ablation_tasks.begin(), c.ablation_tasks.end(), task) != c.ablation_tasks.end();
    for (int index = 0; index < c.scenarios; ++index) {
      const ScenarioTruth t = GroundTruth(task, meshes, index, c);
      const auto scenario_start = Clock::now();
      const std::vector<char> all(t.grasps.size(), 1);
      const std::vector<int> vanilla = ExecutedGrasps(t.grasps, all, c.top_k);
      // Noise outcomes per grasp, shared by every method that executes it.
      std::vector<int> noise(t.grasps.size(), -1);
      std::vector<std::vector<char>> decisions;
      const FilterRun prepared = PrepareFilter(t.scenario.scene, t.grasps, {});
      for (size_t m = 0; m < c.methods.size(); ++m) {
        const MethodRun run =
            RunMethod(c.methods[m], task, t.scenario.scene, prepared, c.max_seconds);
        decisions.push_back(run.feasible);
        if (!run.skipped.empty()) {
          skipped[c.methods[m]] = run.skipped;
          continue;
        }
        seconds[m] += run.seconds;
        const std::vector<int> executed = ExecutedGrasps(t.grasps, run.feasible, c.top_k);
        scores[m] += ScoreMethod(run.feasible, executed, t.successful, vanilla);
        for (int i : executed) {
          if (noise[i] < 0) {
            noise[i] = t.successful[i] ? t.oracle->NoiseSuccesses(t.place[i], c.noise_translation,
                                                                  c.noise_rotation, c.noise_draws,
                                                                  t.scenario.scene.grasps.seed + i)
                                       : 0;
          }
          noise_draws[m] += c.noise_draws;
          noise_hits[m] += noise[i];
        }
      }
      for (size_t i = 0; i < t.grasps.size(); ++i) {
        const Grasp& g = t.grasps[i];
        char row[256];
        std::snprintf(row, sizeof row, "%s,%s,%d,%d,%.6f,%s,%d,%s,%d,%d", task.c_str(),
                      meshes.c_str(), index, g.id, g.quality, g.part.c_str(), t.pick[i].ok,
                      t.pick[i].reason.c_str(), t.place[i].achievable, t.successful[i]);
        per_grasp += row;
        for (const auto& d : decisions) per_grasp += d[i] ? ",1" : ",0";
        per_grasp += "\n";
      }
      if (ablate) {
        for (size_t k = 0; k < c.ablation_sets.size(); ++k) {
          Scene scene = t.scenario.scene;
          scene.placing_set = ScenarioPlacingSet(t.scenario, c.ablation_sets[k]);
          const MethodRun run = RunMethod(kDiscreteMethod, task, scene,
                                          PrepareFilter(scene, t.grasps, {}), c.max_seconds);
          ablation_scores[k] += ScoreMethod(
              run.feasible, ExecutedGrasps(t.grasps, run.feasible, c.top_k), t.successful, vanilla);
        }
      }
      scenarios.push_back(ScenarioManifest(t));
      std::printf("%s (%s) %d: %zu grasps, %ld successful by the oracle (%.1f s), methods %.1f s\n",
                  task.c_str(), meshes.c_str(), index, t.grasps.size(),
                  static_cast<long>(std::count(t.successful.begin(), t.successful.end(), 1)),
                  t.seconds, SecondsSince(scenario_start));
      std::fflush(stdout);
      bar.Advance();
    }
    for (size_t m = 0; m < c.methods.size(); ++m) {
      if (skipped.contains(c.methods[m])) continue;
      const MethodScore& s = scores[m];
      char row[512];
      std::snprintf(row, sizeof row, "%s,%s,%s,%ld,%ld,%s,%ld,%ld,%s,%.3f\n", task.c_str(),
                    meshes.c_str(), c.methods[m].c_str(), s.executed, s.successes,
                    Rate(s.successes, s.executed).c_str(), noise_draws[m], noise_hits[m],
                    Rate(noise_hits[m], noise_draws[m]).c_str(), seconds[m]);
      success += row;
      std::snprintf(row, sizeof row, "%s,%s,%s,%ld,%ld,%s,%ld,%ld,%s\n", task.c_str(),
                    meshes.c_str(), c.methods[m].c_str(), s.recall_vanilla_total,
                    s.recall_vanilla_hits,
                    Rate(s.recall_vanilla_hits, s.recall_vanilla_total).c_str(), s.recall_all_total,
                    s.recall_all_hits, Rate(s.recall_all_hits, s.recall_all_total).c_str());
      recall += row;
    }
    if (ablate) {
      for (size_t k = 0; k < c.ablation_sets.size(); ++k) {
        const MethodScore& s = ablation_scores[k];
        char row[256];
        std::snprintf(row, sizeof row, "%s,%s,%s,%ld,%ld,%s,%ld,%ld,%s\n", task.c_str(),
                      meshes.c_str(), ToString(c.ablation_sets[k]), s.executed, s.successes,
                      Rate(s.successes, s.executed).c_str(), s.recall_all_hits, s.recall_all_total,
                      Rate(s.recall_all_hits, s.recall_all_total).c_str());
        ablation += row;
      }
    }
  }
  nlohmann::json manifest = CommonManifest(c, "paper_tables", commit);
  manifest["methods"] = c.methods;
  manifest["methods_not_run"] = skipped;
  manifest["variants_not_run"] = skipped_variants;
  manifest["top_k"] = c.top_k;
  manifest["max_seconds_per_grasp"] = c.max_seconds;
  manifest["d_safe"] = 0.005;
  manifest["ablation"] = {{"tasks", c.ablation_tasks}, {"method", kDiscreteMethod}};
  manifest["noise"] = {{"sigma_translation", c.noise_translation},
                       {"sigma_rotation", c.noise_rotation},
                       {"draws", c.noise_draws}};
  manifest["scenarios"] = scenarios;
  manifest["outputs"] = {"success.csv", "recall.csv", "ablation.csv", "per_grasp.csv"};
  manifest["wall_s"] = SecondsSince(start);
  std::filesystem::create_directories(out_dir);
  OutputFiles outputs;
  outputs.AddText(out_dir + "/success.csv", success);
  outputs.AddText(out_dir + "/recall.csv", recall);
  outputs.AddText(out_dir + "/ablation.csv", ablation);
  outputs.AddText(out_dir + "/per_grasp.csv", per_grasp);
  outputs.AddText(out_dir + "/manifest.json", manifest.dump(1) + "\n");
  outputs.Commit();
}

void RunSweep(const PaperExperimentConfig& c, const std::string& out_dir, const std::string& commit,
              bool progress) {
  const auto start = Clock::now();
  std::string csv =
      "task,meshes,method,d_safe,step_scale,executed,successes,success_rate,recall_all_hits,"
      "all_successful,recall_all,seconds\n";
  nlohmann::json scenarios = nlohmann::json::array();
  const long settings = static_cast<long>(c.sweep_d_safe.size() * c.sweep_step_scales.size() *
                                          c.sweep_methods.size());
  nlohmann::json skipped_variants = nlohmann::json::object();
  PaperExperimentConfig swept = c;
  swept.meshes = c.sweep_meshes;
  const auto variants = Variants(swept, &skipped_variants);
  ProgressBar bar("sweep", static_cast<long>(variants.size()) * c.scenarios * settings, progress);
  for (const auto& [task, meshes] : variants) {
    std::vector<ScenarioTruth> truths;
    for (int index = 0; index < c.scenarios; ++index) {
      truths.push_back(GroundTruth(task, meshes, index, c));
      scenarios.push_back(ScenarioManifest(truths.back()));
    }
    for (double d_safe : c.sweep_d_safe) {
      for (double scale : c.sweep_step_scales) {
        std::vector<MethodScore> scores(c.sweep_methods.size());
        std::vector<double> seconds(c.sweep_methods.size(), 0);
        for (const ScenarioTruth& t : truths) {
          TaskScenario scaled = t.scenario;
          scaled.linear.step *= scale;
          scaled.rotation.step *= scale;
          Scene scene = t.scenario.scene;
          scene.placing_set = ScenarioPlacingSet(scaled, PlacingSetKind::kProduct);
          FilterSettings settings;
          settings.d_safe = d_safe;
          const FilterRun prepared = PrepareFilter(scene, t.grasps, settings);
          const std::vector<char> all(t.grasps.size(), 1);
          const std::vector<int> vanilla = ExecutedGrasps(t.grasps, all, c.top_k);
          for (size_t m = 0; m < c.sweep_methods.size(); ++m) {
            const MethodRun run =
                RunMethod(c.sweep_methods[m], task, scene, prepared, c.max_seconds);
            seconds[m] += run.seconds;
            scores[m] += ScoreMethod(run.feasible, ExecutedGrasps(t.grasps, run.feasible, c.top_k),
                                     t.successful, vanilla);
            bar.Advance();
          }
        }
        for (size_t m = 0; m < c.sweep_methods.size(); ++m) {
          const MethodScore& score = scores[m];
          char row[256];
          std::snprintf(row, sizeof row, "%s,%s,%s,%g,%g,%ld,%ld,%s,%ld,%ld,%s,%.3f\n",
                        task.c_str(), meshes.c_str(), c.sweep_methods[m].c_str(), d_safe, scale,
                        score.executed, score.successes,
                        Rate(score.successes, score.executed).c_str(), score.recall_all_hits,
                        score.recall_all_total,
                        Rate(score.recall_all_hits, score.recall_all_total).c_str(), seconds[m]);
          csv += row;
        }
        std::printf("sweep %s (%s) d_safe %g, steps x%g done\n", task.c_str(), meshes.c_str(),
                    d_safe, scale);
        std::fflush(stdout);
      }
    }
  }
  nlohmann::json manifest = CommonManifest(c, "sweep", commit);
  manifest["meshes"] = c.sweep_meshes;
  manifest["sweep"] = {{"d_safe", c.sweep_d_safe},
                       {"step_scales", c.sweep_step_scales},
                       {"methods", c.sweep_methods}};
  manifest["top_k"] = c.top_k;
  manifest["variants_not_run"] = skipped_variants;
  manifest["scenarios"] = scenarios;
  manifest["outputs"] = {"sweep.csv"};
  manifest["wall_s"] = SecondsSince(start);
  std::filesystem::create_directories(out_dir);
  OutputFiles outputs;
  outputs.AddText(out_dir + "/sweep.csv", csv);
  outputs.AddText(out_dir + "/manifest.json", manifest.dump(1) + "\n");
  outputs.Commit();
}

}  // namespace placegrasp
