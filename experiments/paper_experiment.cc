#include "experiments/paper_experiment.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "core/atomic_file.h"
#include "core/grasp_proposals.h"
#include "core/progress_bar.h"
#include "core/task_filter.h"
#include "core/yaml_file.h"
#include "experiments/config_reading.h"
#include "experiments/paper_metrics.h"
#include "solvers/solver_filter.h"
#include "solvers/solver_registry.h"

namespace placegrasp {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<std::string> DefaultMethods() {
  std::vector<std::string> methods = {"vanilla", "sodg"};
  for (const std::string& m : PlacementSolverNames()) methods.push_back(m);
  return methods;
}

void CheckMethod(const std::string& path, const YAML::Node& node, const std::string& key,
                 const std::string& method) {
  const std::vector<std::string> known = DefaultMethods();
  if (std::find(known.begin(), known.end(), method) != known.end()) return;
  std::string list;
  for (const std::string& m : known) list += (list.empty() ? "" : ", ") + m;
  FailAt(path, node, key, "unknown method '" + method + "'; use " + list);
}

// One scenario with its candidates and their ground truth.
struct ScenarioTruth {
  TaskScenario scenario;
  std::vector<Grasp> grasps;
  std::vector<PickTruth> pick;
  std::vector<PlaceTruth> place;
  std::vector<char> successful;
  std::unique_ptr<GroundTruthOracle> oracle;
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
  t.oracle = std::make_unique<GroundTruthOracle>(t.scenario, c.oracle);
  const GroundTruthOracle& oracle = *t.oracle;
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
// `prepared` is the scene's PrepareTaskFilter over the candidates, shared by the methods (its
// grid build is not in their times).
MethodRun RunMethod(const std::string& method, const std::string& task, const Scene& scene,
                    const TaskFilterRun& prepared, double max_seconds) {
  const std::vector<Grasp>& grasps = prepared.grasps;
  MethodRun run;
  const auto start = Clock::now();
  run.feasible.assign(grasps.size(), 0);
  if (method == "vanilla" || method == "sodg") {
    for (size_t i = 0; i < grasps.size(); ++i) {
      run.feasible[i] = method == "vanilla" || SodgFeasible(task, grasps[i].part);
    }
    run.seconds = SecondsSince(start);
    return run;
  }
  DiscreteFilterResult result;
  if (method == "discrete") {
    result = RunDiscreteFilter(grasps, prepared.placements, scene.object.X_WO0, *prepared.checker);
  } else {
    SolverOptions options;
    options.max_seconds = max_seconds;
    const auto solver = MakePlacementSolver(method, OptionsForRun(method, options, prepared.steps));
    if (!solver->available()) {
      run.skipped = solver->unavailable_reason();
      return run;
    }
    if (!scene.placing_set.parametrised()) {
      run.skipped = "a continuous solver needs a parametrised placing set";
      return run;
    }
    result = RunSolverFilter(grasps, scene.placing_set, scene.object.X_WO0, *prepared.checker,
                             SolverFieldFor(prepared, SolverField::kCubic), *solver);
  }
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

std::string ExperimentKind(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path, "experiment");
  if (!root.IsMap() || !root["experiment"] || !root["experiment"].IsScalar()) {
    throw std::invalid_argument(path +
                                ": an experiment file needs `experiment: paper_tables`, "
                                "`experiment: solver_comparison` or `experiment: sensing`");
  }
  return root["experiment"].as<std::string>();
}

PaperExperimentConfig LoadPaperExperimentConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path, "experiment");
  if (!root.IsMap()) throw std::invalid_argument(path + ": an experiment file needs a mapping");
  CheckKnownKeys(path, root,
                 {"experiment", "tasks", "meshes", "data", "real_hanging_scene", "scenarios",
                  "seed", "grasps", "top_k", "methods", "max_seconds", "ablation_tasks",
                  "ablation_sets", "oracle", "noise", "sweep"});
  if (!root["experiment"] || root["experiment"].as<std::string>() != "paper_tables") {
    FailAt(path, root["experiment"], "experiment", "must be paper_tables");
  }
  PaperExperimentConfig c;
  c.path = path;
  c.methods = DefaultMethods();
  const std::vector<std::string> known_tasks = PaperTaskNames();
  const auto read_tasks = [&](const char* key, std::vector<std::string>* tasks) {
    if (!root[key]) return;
    *tasks = ReadList<std::string>(path, root[key], key);
    for (const std::string& t : *tasks) {
      if (std::find(known_tasks.begin(), known_tasks.end(), t) == known_tasks.end()) {
        FailAt(path, root[key], key,
               "unknown task '" + t + "'; use mug-hanging, mug-placing or connector-insertion");
      }
    }
  };
  read_tasks("tasks", &c.tasks);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  c.real.data_dir = (folder / "../../../shared/data").lexically_normal().string();
  c.real.hanging_scene = (folder / "ycb_mug_ndf_rack.yaml").lexically_normal().string();
  if (root["data"]) c.real.data_dir = (folder / root["data"].as<std::string>()).string();
  if (root["real_hanging_scene"]) {
    c.real.hanging_scene = (folder / root["real_hanging_scene"].as<std::string>()).string();
  }
  if (root["meshes"]) {
    c.meshes = ReadList<std::string>(path, root["meshes"], "meshes");
    for (const std::string& m : c.meshes) {
      if (m != "procedural" && m != "real") {
        FailAt(path, root["meshes"], "meshes", "unknown '" + m + "'; use procedural or real");
      }
    }
  }
  read_tasks("ablation_tasks", &c.ablation_tasks);
  if (root["scenarios"]) c.scenarios = ReadInteger(path, root["scenarios"], "scenarios", 1, 1000);
  if (root["seed"]) c.seed = ReadInteger(path, root["seed"], "seed", 0, 1L << 62);
  if (root["grasps"]) c.grasps = ReadInteger(path, root["grasps"], "grasps", 1, 100000);
  if (root["top_k"]) c.top_k = ReadInteger(path, root["top_k"], "top_k", 1, 100000);
  if (root["max_seconds"]) c.max_seconds = ReadPositive(path, root["max_seconds"], "max_seconds");
  if (root["methods"]) {
    c.methods = ReadList<std::string>(path, root["methods"], "methods");
    for (const std::string& m : c.methods) CheckMethod(path, root["methods"], "methods", m);
  }
  if (root["ablation_sets"]) {
    c.ablation_sets.clear();
    for (const std::string& name :
         ReadList<std::string>(path, root["ablation_sets"], "ablation_sets")) {
      try {
        c.ablation_sets.push_back(PlacingSetKindFromString(name));
      } catch (const std::invalid_argument& e) {
        FailAt(path, root["ablation_sets"], "ablation_sets", e.what());
      }
    }
  }
  if (const YAML::Node o = root["oracle"]) {
    if (!o.IsMap()) FailAt(path, o, "oracle", "needs a mapping");
    CheckKnownKeys(path, o, {"refinement", "motion_step", "pregrasp_distance", "friction"});
    if (o["refinement"])
      c.oracle.refinement = ReadPositive(path, o["refinement"], "oracle.refinement");
    if (o["motion_step"])
      c.oracle.motion_step = ReadPositive(path, o["motion_step"], "oracle.motion_step");
    if (o["pregrasp_distance"]) {
      c.oracle.pregrasp_distance =
          ReadPositive(path, o["pregrasp_distance"], "oracle.pregrasp_distance");
    }
    if (o["friction"]) c.oracle.friction = ReadPositive(path, o["friction"], "oracle.friction");
    try {
      c.oracle.Validate();
    } catch (const std::invalid_argument& e) {
      FailAt(path, o, "oracle", e.what());
    }
  }
  if (const YAML::Node n = root["noise"]) {
    if (!n.IsMap()) FailAt(path, n, "noise", "needs a mapping");
    CheckKnownKeys(path, n, {"sigma_translation", "sigma_rotation", "draws"});
    if (n["sigma_translation"]) {
      c.noise_translation = ReadPositive(path, n["sigma_translation"], "noise.sigma_translation");
    }
    if (n["sigma_rotation"]) {
      c.noise_rotation = ReadPositive(path, n["sigma_rotation"], "noise.sigma_rotation");
    }
    if (n["draws"]) c.noise_draws = ReadInteger(path, n["draws"], "noise.draws", 0, 100000);
  }
  if (const YAML::Node s = root["sweep"]) {
    if (!s.IsMap()) FailAt(path, s, "sweep", "needs a mapping");
    CheckKnownKeys(path, s, {"d_safe", "step_scales", "methods", "meshes"});
    if (s["meshes"]) {
      c.sweep_meshes = ReadList<std::string>(path, s["meshes"], "sweep.meshes");
      for (const std::string& m : c.sweep_meshes) {
        if (m != "procedural" && m != "real") {
          FailAt(path, s["meshes"], "sweep.meshes", "unknown '" + m + "'; use procedural or real");
        }
      }
    }
    if (s["d_safe"]) {
      c.sweep_d_safe = ReadList<double>(path, s["d_safe"], "sweep.d_safe");
      for (double d : c.sweep_d_safe) {
        if (!(d >= 0) || !std::isfinite(d))
          FailAt(path, s["d_safe"], "sweep.d_safe", "must be ≥ 0");
      }
    }
    if (s["step_scales"]) {
      c.sweep_step_scales = ReadList<double>(path, s["step_scales"], "sweep.step_scales");
      for (double v : c.sweep_step_scales) {
        if (!(v > 0) || !std::isfinite(v)) {
          FailAt(path, s["step_scales"], "sweep.step_scales", "must be positive");
        }
      }
    }
    if (s["methods"]) {
      c.sweep_methods = ReadList<std::string>(path, s["methods"], "sweep.methods");
      for (const std::string& m : c.sweep_methods) {
        CheckMethod(path, s["methods"], "sweep.methods", m);
      }
    }
  }
  return c;
}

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
      const TaskFilterRun prepared = PrepareTaskFilter(t.scenario.scene, t.grasps, {});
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
          const MethodRun run = RunMethod("discrete", task, scene,
                                          PrepareTaskFilter(scene, t.grasps, {}), c.max_seconds);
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
  manifest["ablation"] = {{"tasks", c.ablation_tasks}, {"method", "discrete"}};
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
          TaskFilterOptions options;
          options.d_safe = d_safe;
          const TaskFilterRun prepared = PrepareTaskFilter(scene, t.grasps, options);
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
