#include "experiments/runners/paper_experiment.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/filter/filter_run.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/enum_names.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/evaluation/paper_metrics.h"
#include "experiments/runners/method_runs.h"
#include "experiments/shards/sharded_experiment.h"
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

ScenarioTruth GroundTruth(const std::string& task, const std::string& meshes, int index,
                          const PaperExperimentConfig& c) {
  const auto start = Clock::now();
  ScenarioTruth t;
  t.scenario = MakeTaskScenario(task, index, c.seed, c.GraspsFor(task, meshes),
                                meshes == "real" ? &c.real : nullptr, c.prior_breaking);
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
          {"breaks_prior", t.scenario.breaks_prior},
          {"grasp_seed", t.scenario.scene.grasps.seed},
          {"grasps", t.grasps.size()},
          {"environment_parts", t.scenario.scene.environment.size()},
          {"true_placements", t.true_placements},
          {"pick_ok", picks},
          {"achievable", achievable},
          {"successful", std::count(t.successful.begin(), t.successful.end(), 1)}};
}

// The manifest's part both the paper tables and the sweep share (MergeShards adds the config,
// commit, hash, date and hosts).
nlohmann::json CommonManifest(const PaperExperimentConfig& c, const nlohmann::json& skipped) {
  return {{"seed", c.seed},
          {"scenarios_per_task", c.scenarios},
          {"real_meshes", {{"data", c.real.data_dir}, {"hanging_scene", c.real.hanging_scene}}},
          {"variants_not_run", skipped},
          {"grasps_per_scenario", GraspCounts(c)},
          {"grasp_detector", "antipodal (seeded per scenario)"},
          {"top_k", c.top_k},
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

// One shard of the paper tables or the sweep: a task × meshes × scenario, which shares its
// ground truth (the oracle, the costliest part) among every method and setting.
struct ScenarioShard {
  std::string task, meshes;
  int index = 0;
  std::string id() const { return task + "." + meshes + "." + std::to_string(index); }
};

// The shards of `meshes` × tasks × scenarios, in that order (the tables' order).
class ScenarioShards : public ShardedExperiment {
 public:
  // The paper tables' meshes, or the sweep's.
  ScenarioShards(PaperExperimentConfig config, bool sweep) : c_(std::move(config)) {
    PaperExperimentConfig chosen = c_;
    if (sweep) chosen.meshes = c_.sweep_meshes;
    meshes_ = chosen.meshes;
    for (const auto& [task, kind] : PaperVariants(chosen, &skipped_)) {
      for (int index = 0; index < c_.scenarios; ++index) units_.push_back({task, kind, index});
    }
  }
  std::vector<std::string> inputs() const override {
    std::vector<std::string> files = {c_.path};
    if (!skipped_.contains("real")) {
      for (const std::string& m : meshes_) {
        if (m == "real") files.push_back(c_.real.hanging_scene);
      }
    }
    return files;
  }
  std::vector<std::string> shards() const override { return UnitIds(units_); }

 protected:
  const ScenarioShard& Unit(const std::string& id) const {
    return UnitOfShard(units_, id, c_.path,
                       skipped_.contains("real") ? " here (skipping the real-mesh variants: " +
                                                       skipped_.at("real").get<std::string>() + ")"
                                                 : std::string());
  }
  // The results of consecutive shards of one task × meshes, in order.
  template <typename Visit>
  void ForEachVariant(const std::vector<nlohmann::json>& results, const Visit& visit) const {
    for (size_t begin = 0; begin < units_.size();) {
      size_t end = begin;
      while (end < units_.size() && units_[end].task == units_[begin].task &&
             units_[end].meshes == units_[begin].meshes) {
        ++end;
      }
      visit(units_[begin].task, units_[begin].meshes, results.begin() + begin,
            results.begin() + end);
      begin = end;
    }
  }

  PaperExperimentConfig c_;
  std::vector<std::string> meshes_;  ///< the paper tables' or the sweep's
  nlohmann::json skipped_ = nlohmann::json::object();
  std::vector<ScenarioShard> units_;
};

std::string TimingRow(const ScenarioShard& u, const std::string& stage, double seconds) {
  char row[256];
  std::snprintf(row, sizeof row, "%s,%s,%d,%s,%.3f\n", u.task.c_str(), u.meshes.c_str(), u.index,
                stage.c_str(), seconds);
  return row;
}

constexpr char kTimingsHeader[] = "task,meshes,scenario,stage,seconds\n";

std::string TimingsCsv(const std::vector<nlohmann::json>& results) {
  std::string csv = kTimingsHeader;
  for (const nlohmann::json& r : results) csv += r.at("timings").get<std::string>();
  return csv;
}

class PaperTables : public ScenarioShards {
 public:
  explicit PaperTables(PaperExperimentConfig config) : ScenarioShards(std::move(config), false) {}
  std::string kind() const override { return "paper_tables"; }
  nlohmann::json RunShard(const std::string& id, ProgressBar& log) const override;
  MergedTables Merge(const std::vector<nlohmann::json>& results) const override;
};

nlohmann::json PaperTables::RunShard(const std::string& id, ProgressBar& log) const {
  const ScenarioShard& u = Unit(id);
  const ScenarioTruth t = GroundTruth(u.task, u.meshes, u.index, c_);
  std::string timings = TimingRow(u, "oracle", t.seconds);
  const auto scenario_start = Clock::now();
  const std::vector<char> all(t.grasps.size(), 1);
  const std::vector<int> vanilla = ExecutedGrasps(t.grasps, all, c_.top_k);
  // Noise outcomes per grasp, shared by every method that executes it.
  std::vector<int> noise(t.grasps.size(), -1);
  std::vector<std::vector<char>> decisions;
  nlohmann::json methods = nlohmann::json::object();
  const FilterRun prepared = PrepareFilter(t.scenario.scene, t.grasps, {});
  for (const std::string& method : c_.methods) {
    const MethodRun run = RunMethod(method, u.task, t.scenario.scene, prepared, c_.max_seconds);
    decisions.push_back(run.feasible);
    if (!run.skipped.empty()) {
      methods[method] = {{"skipped", run.skipped}};
      continue;
    }
    timings += TimingRow(u, method, run.seconds);
    const std::vector<int> executed = ExecutedGrasps(t.grasps, run.feasible, c_.top_k);
    long draws = 0, hits = 0;
    for (int i : executed) {
      if (noise[i] < 0) {
        noise[i] = t.successful[i] ? t.oracle->NoiseSuccesses(t.place[i], c_.noise_translation,
                                                              c_.noise_rotation, c_.noise_draws,
                                                              t.scenario.scene.grasps.seed + i)
                                   : 0;
      }
      draws += c_.noise_draws;
      hits += noise[i];
    }
    methods[method] = {{"score", ScoreMethod(run.feasible, executed, t.successful, vanilla)},
                       {"noise_draws", draws},
                       {"noise_hits", hits}};
  }
  std::string per_grasp;
  for (size_t i = 0; i < t.grasps.size(); ++i) {
    const Grasp& g = t.grasps[i];
    char row[256];
    std::snprintf(row, sizeof row, "%s,%s,%d,%d,%.6f,%s,%d,%s,%d,%d", u.task.c_str(),
                  u.meshes.c_str(), u.index, g.id, g.quality, g.part.c_str(), t.pick[i].ok,
                  t.pick[i].reason.c_str(), t.place[i].achievable, t.successful[i]);
    per_grasp += row;
    for (const auto& d : decisions) per_grasp += d[i] ? ",1" : ",0";
    per_grasp += "\n";
  }
  nlohmann::json ablation = nlohmann::json::array();
  if (std::find(c_.ablation_tasks.begin(), c_.ablation_tasks.end(), u.task) !=
      c_.ablation_tasks.end()) {
    for (const PlacingSetKind set : c_.ablation_sets) {
      Scene scene = t.scenario.scene;
      scene.placing_set = ScenarioPlacingSet(t.scenario, set);
      const MethodRun run = RunMethod(kDiscreteMethod, u.task, scene,
                                      PrepareFilter(scene, t.grasps, {}), c_.max_seconds);
      timings += TimingRow(u, std::string("ablation ") + ToString(set), run.seconds);
      ablation.push_back(ScoreMethod(run.feasible, ExecutedGrasps(t.grasps, run.feasible, c_.top_k),
                                     t.successful, vanilla));
    }
  }
  log.Print("%s (%s) %d: %zu grasps, %ld successful by the oracle (%.1f s), methods %.1f s\n",
            u.task.c_str(), u.meshes.c_str(), u.index, t.grasps.size(),
            static_cast<long>(std::count(t.successful.begin(), t.successful.end(), 1)), t.seconds,
            SecondsSince(scenario_start));
  return {{"scenario", ScenarioManifest(t)},
          {"methods", methods},
          {"per_grasp", per_grasp},
          {"ablation", ablation},
          {"timings", timings}};
}

MergedTables PaperTables::Merge(const std::vector<nlohmann::json>& results) const {
  std::string per_grasp =
      "task,meshes,scenario,grasp,quality,part,pick_ok,pick_reason,achievable,successful";
  for (const std::string& m : c_.methods) per_grasp += "," + m;
  per_grasp += "\n";
  std::string success =
      "task,meshes,method,executed,successes,success_rate,noise_draws,noise_successes,"
      "noise_success_rate\n";
  std::string recall =
      "task,meshes,method,vanilla_successful,recall_vanilla_hits,recall_vanilla,all_successful,"
      "recall_all_hits,recall_all\n";
  std::string ablation =
      "task,meshes,placing_set,executed,successes,success_rate,recall_all_hits,"
      "all_successful,recall_all\n";
  nlohmann::json scenarios = nlohmann::json::array(), skipped = nlohmann::json::object();
  ForEachVariant(
      results, [&](const std::string& task, const std::string& meshes, auto begin, auto end) {
        std::vector<MethodScore> scores(c_.methods.size());
        std::vector<long> noise_draws(c_.methods.size(), 0), noise_hits(c_.methods.size(), 0);
        std::vector<MethodScore> ablation_scores(c_.ablation_sets.size());
        bool ablate = false;
        for (auto r = begin; r != end; ++r) {
          per_grasp += (*r).at("per_grasp").template get<std::string>();
          scenarios.push_back((*r).at("scenario"));
          for (size_t m = 0; m < c_.methods.size(); ++m) {
            const nlohmann::json& run = (*r).at("methods").at(c_.methods[m]);
            if (run.contains("skipped")) {
              skipped[c_.methods[m]] = run.at("skipped");
              continue;
            }
            scores[m] += run.at("score").template get<MethodScore>();
            noise_draws[m] += run.at("noise_draws").template get<long>();
            noise_hits[m] += run.at("noise_hits").template get<long>();
          }
          const nlohmann::json& sets = (*r).at("ablation");
          ablate = !sets.empty();
          for (size_t k = 0; k < sets.size(); ++k)
            ablation_scores[k] += sets.at(k).template get<MethodScore>();
        }
        for (size_t m = 0; m < c_.methods.size(); ++m) {
          if (skipped.contains(c_.methods[m])) continue;
          const MethodScore& s = scores[m];
          char row[512];
          std::snprintf(row, sizeof row, "%s,%s,%s,%ld,%ld,%s,%ld,%ld,%s\n", task.c_str(),
                        meshes.c_str(), c_.methods[m].c_str(), s.executed, s.successes,
                        Rate(s.successes, s.executed).c_str(), noise_draws[m], noise_hits[m],
                        Rate(noise_hits[m], noise_draws[m]).c_str());
          success += row;
          std::snprintf(
              row, sizeof row, "%s,%s,%s,%ld,%ld,%s,%ld,%ld,%s\n", task.c_str(), meshes.c_str(),
              c_.methods[m].c_str(), s.recall_vanilla_total, s.recall_vanilla_hits,
              Rate(s.recall_vanilla_hits, s.recall_vanilla_total).c_str(), s.recall_all_total,
              s.recall_all_hits, Rate(s.recall_all_hits, s.recall_all_total).c_str());
          recall += row;
        }
        if (!ablate) return;
        for (size_t k = 0; k < c_.ablation_sets.size(); ++k) {
          const MethodScore& s = ablation_scores[k];
          char row[256];
          std::snprintf(row, sizeof row, "%s,%s,%s,%ld,%ld,%s,%ld,%ld,%s\n", task.c_str(),
                        meshes.c_str(), ToString(c_.ablation_sets[k]), s.executed, s.successes,
                        Rate(s.successes, s.executed).c_str(), s.recall_all_hits,
                        s.recall_all_total, Rate(s.recall_all_hits, s.recall_all_total).c_str());
          ablation += row;
        }
      });
  MergedTables merged;
  merged.files = {{"success.csv", success},
                  {"recall.csv", recall},
                  {"ablation.csv", ablation},
                  {"per_grasp.csv", per_grasp},
                  {"timings.csv", TimingsCsv(results)}};
  merged.manifest = CommonManifest(c_, skipped_);
  merged.manifest["meshes"] = c_.meshes;
  merged.manifest["methods"] = c_.methods;
  merged.manifest["methods_not_run"] = skipped;
  merged.manifest["max_seconds_per_grasp"] = c_.max_seconds;
  merged.manifest["d_safe"] = 0.005;
  merged.manifest["ablation"] = {{"tasks", c_.ablation_tasks}, {"method", kDiscreteMethod}};
  merged.manifest["noise"] = {{"sigma_translation", c_.noise_translation},
                              {"sigma_rotation", c_.noise_rotation},
                              {"draws", c_.noise_draws}};
  merged.manifest["scenarios"] = scenarios;
  return merged;
}

class Sweep : public ScenarioShards {
 public:
  explicit Sweep(PaperExperimentConfig config) : ScenarioShards(std::move(config), true) {}
  std::string kind() const override { return "sweep"; }
  nlohmann::json RunShard(const std::string& id, ProgressBar& log) const override;
  MergedTables Merge(const std::vector<nlohmann::json>& results) const override;
};

nlohmann::json Sweep::RunShard(const std::string& id, ProgressBar& log) const {
  const ScenarioShard& u = Unit(id);
  const ScenarioTruth t = GroundTruth(u.task, u.meshes, u.index, c_);
  std::string timings = TimingRow(u, "oracle", t.seconds);
  const std::vector<char> all(t.grasps.size(), 1);
  const std::vector<int> vanilla = ExecutedGrasps(t.grasps, all, c_.top_k);
  nlohmann::json scores = nlohmann::json::array();  // d_safe × step scale × method
  for (double d_safe : c_.sweep_d_safe) {
    for (double scale : c_.sweep_step_scales) {
      TaskScenario scaled = t.scenario;
      scaled.linear.step *= scale;
      scaled.rotation.step *= scale;
      Scene scene = t.scenario.scene;
      scene.placing_set = ScenarioPlacingSet(scaled, PlacingSetKind::kProduct);
      FilterSettings settings;
      settings.d_safe = d_safe;
      const FilterRun prepared = PrepareFilter(scene, t.grasps, settings);
      for (const std::string& method : c_.sweep_methods) {
        const MethodRun run = RunMethod(method, u.task, scene, prepared, c_.max_seconds);
        char stage[96];
        std::snprintf(stage, sizeof stage, "%s d_safe %g steps x%g", method.c_str(), d_safe, scale);
        timings += TimingRow(u, stage, run.seconds);
        scores.push_back(ScoreMethod(run.feasible, ExecutedGrasps(t.grasps, run.feasible, c_.top_k),
                                     t.successful, vanilla));
      }
    }
  }
  log.Print("sweep %s (%s) %d done\n", u.task.c_str(), u.meshes.c_str(), u.index);
  return {{"scenario", ScenarioManifest(t)}, {"scores", scores}, {"timings", timings}};
}

MergedTables Sweep::Merge(const std::vector<nlohmann::json>& results) const {
  std::string csv =
      "task,meshes,method,d_safe,step_scale,executed,successes,success_rate,recall_all_hits,"
      "all_successful,recall_all\n";
  nlohmann::json scenarios = nlohmann::json::array();
  ForEachVariant(results, [&](const std::string& task, const std::string& meshes, auto begin,
                              auto end) {
    std::vector<MethodScore> scores(c_.sweep_d_safe.size() * c_.sweep_step_scales.size() *
                                    c_.sweep_methods.size());
    for (auto r = begin; r != end; ++r) {
      scenarios.push_back((*r).at("scenario"));
      for (size_t k = 0; k < scores.size(); ++k) {
        scores[k] += (*r).at("scores").at(k).template get<MethodScore>();
      }
    }
    size_t k = 0;
    for (double d_safe : c_.sweep_d_safe) {
      for (double scale : c_.sweep_step_scales) {
        for (const std::string& method : c_.sweep_methods) {
          const MethodScore& s = scores[k++];
          char row[256];
          std::snprintf(row, sizeof row, "%s,%s,%s,%g,%g,%ld,%ld,%s,%ld,%ld,%s\n", task.c_str(),
                        meshes.c_str(), method.c_str(), d_safe, scale, s.executed, s.successes,
                        Rate(s.successes, s.executed).c_str(), s.recall_all_hits,
                        s.recall_all_total, Rate(s.recall_all_hits, s.recall_all_total).c_str());
          csv += row;
        }
      }
    }
  });
  MergedTables merged;
  merged.files = {{"sweep.csv", csv}, {"timings.csv", TimingsCsv(results)}};
  merged.manifest = CommonManifest(c_, skipped_);
  merged.manifest["meshes"] = c_.sweep_meshes;
  merged.manifest["sweep"] = {{"d_safe", c_.sweep_d_safe},
                              {"step_scales", c_.sweep_step_scales},
                              {"methods", c_.sweep_methods}};
  merged.manifest["scenarios"] = scenarios;
  return merged;
}

}  // namespace

std::unique_ptr<ShardedExperiment> PaperExperiment(const PaperExperimentConfig& config) {
  return std::make_unique<PaperTables>(config);
}

std::unique_ptr<ShardedExperiment> SweepExperiment(const PaperExperimentConfig& config) {
  return std::make_unique<Sweep>(config);
}

}  // namespace placegrasp
